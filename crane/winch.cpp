#include "crane/winch.hpp"

#include <algorithm>
#include <cmath>

namespace moonpool::crane {

std::vector<std::string> WinchDef::validate(const std::string& who) const {
  std::vector<std::string> p;
  const std::string w = who + ": winch ";
  if (!(min_length > 0.0)) p.push_back(w + "min_length must be > 0 m");
  if (!(max_length >= min_length && std::isfinite(max_length)))
    p.push_back(w + "max_length must be finite and at least min_length");
  if (!(length >= min_length && length <= max_length))
    p.push_back(w + "length must lie in [min_length, max_length]");
  if (!(max_speed > 0.0 && std::isfinite(max_speed))) p.push_back(w + "max_speed must be > 0 m/s");
  if (!(acceleration > 0.0 && std::isfinite(acceleration))) p.push_back(w + "acceleration must be > 0 m/s^2");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const WinchRun& r = runs[i];
    const std::string ri = w + "runs[" + std::to_string(i) + "]: ";
    if (!(r.t_stop > r.t_start)) p.push_back(ri + "t_stop must be after t_start");
    if (!(std::abs(r.speed) <= max_speed)) p.push_back(ri + "|speed| must not exceed max_speed");
    for (std::size_t j = 0; j < i; ++j)
      if (r.t_start < runs[j].t_stop && runs[j].t_start < r.t_stop)
        p.push_back(ri + "overlaps runs[" + std::to_string(j) + "]");
  }
  if (mode == WinchMode::ConstantTension) {
    if (!(constant_tension > 0.0 && std::isfinite(constant_tension)))
      p.push_back(w + "constant_tension must be > 0 N");
    if (heave_compensation) p.push_back(w + "heave_compensation applies to the speed mode only");
  }
  if (!(compensation_residual >= 0.0 && compensation_residual <= 1.0))
    p.push_back(w + "compensation_residual must lie in [0, 1]");
  return p;
}

Winch::Winch(const WinchDef& def) : def_(def), drum_length_(def.length), compensating_(def.heave_compensation) {}

void Winch::setSpeed(double speed) { command_ = std::clamp(speed, -def_.max_speed, def_.max_speed); }

void Winch::setHeaveCompensation(bool on) {
  if (on && !compensating_) rereference_ = true;
  compensating_ = on;
}

double Winch::targetSpeed(double t) const {
  for (const WinchRun& r : def_.runs)
    if (t >= r.t_start && t < r.t_stop) return r.speed;
  return command_;
}

void Winch::drive(double target, double dt) {
  const double a = def_.acceleration;
  drum_speed_ += std::clamp(target - drum_speed_, -a * dt, a * dt);
  drum_speed_ = std::clamp(drum_speed_, -def_.max_speed, def_.max_speed);
  drum_length_ += drum_speed_ * dt;
  if (drum_length_ >= def_.max_length || drum_length_ <= def_.min_length) {
    drum_length_ = std::clamp(drum_length_, def_.min_length, def_.max_length);
    drum_speed_ = 0.0;
  }
}

void Winch::update(double t, double tip_z, double tip_vz) {
  if (!started_) {
    started_ = true;
    t_ = t;
    tip_z0_ = tip_z;
  }
  const double dt = t - t_;
  if (dt > 0.0) {
    // speed ramped towards the programme's speed at the start of the step, then the length
    drive(targetSpeed(t_), dt);
    t_ = t;
  }
  if (rereference_) {
    // switched on: count the rise from here, keeping the offset
    rereference_ = false;
    tip_z0_ = tip_z;
    compensation_base_ = compensation_;
  }
  if (compensating_) {
    const double gain = 1.0 - def_.compensation_residual;
    compensation_ = compensation_base_ + gain * (tip_z - tip_z0_);
    compensation_rate_ = gain * tip_vz;
  } else {
    compensation_rate_ = 0.0;
  }
}

void Winch::holdTension(double t, double distance, double EA, double k0) {
  // the length whose stretch carries T: d = L + T (L / EA + 1 / k0), so
  // L = (d - T / k0) / (1 + T / EA)
  const double T = def_.constant_tension;
  const double want = (distance - T / k0) / (1.0 + T / EA);
  if (!started_) {
    started_ = true;
    t_ = t;
    want_ = want;
  }
  const double dt = t - t_;
  if (dt <= 0.0) return;
  const double a = def_.acceleration;
  const double exact = (want - drum_length_) / dt;
  if (std::abs(exact - drum_speed_) <= a * dt && std::abs(exact) <= def_.max_speed) {
    // within the limits the drum lands on the length exactly
    drive(exact, dt);
  } else {
    // out of reach this step: follow the target's speed plus the braking curve of the error
    // (as AxisDrive, in the frame moving with the target), so that it catches up without
    // overshooting
    const double error = want - drum_length_;
    const double brake = 0.5 * (std::sqrt(a * a * dt * dt + 8.0 * a * std::abs(error)) - a * dt);
    drive((want - want_) / dt + std::copysign(brake, error), dt);
  }
  want_ = want;
  t_ = t;
}

}  // namespace moonpool::crane
