#pragma once
// A winch at the crane tip: it sets the unstretched length of its wire. The drum speed follows
// the speed programme (runs with start and stop times, else the script's speed command),
// ramped at the acceleration limit, and stops hard at the length limits (the heave
// compensation offset comes on top of the drum length, outside those limits). Active heave
// compensation pays out (1 - residual) of the crane tip's rise since it was switched on (the
// start, or the script's command), so that only the residual fraction of the tip heave reaches
// the load; switched off, its offset holds. In constant-tension mode the drum
// instead pays out or hauls in each step to the length at which the wire's elastic tension is
// the set tension; when the speed or acceleration limit does not allow that, it follows the
// target on a braking curve and catches up.

#include <string>
#include <vector>

namespace moonpool::crane {

// pay out at speed (negative: haul in) for t_start <= t < t_stop
struct WinchRun {
  double t_start = 0.0;  // [s]
  double t_stop = 0.0;   // [s]
  double speed = 0.0;    // [m/s], positive pays out
};

enum class WinchMode { Speed, ConstantTension };

struct WinchDef {
  WinchMode mode = WinchMode::Speed;
  double length = 10.0;        // initial unstretched wire length, crane tip to wire end [m]
  double min_length = 0.5;     // [m]
  double max_length = 1000.0;  // [m]
  double max_speed = 1.0;      // [m/s]
  double acceleration = 0.2;   // drum acceleration limit [m/s^2]
  std::vector<WinchRun> runs;  // speed programme, runs must not overlap
  double constant_tension = 1e5;  // set tension of the constant-tension mode [N]
  bool heave_compensation = false;  // speed mode only
  double compensation_residual = 0.1;  // fraction of the tip heave left uncompensated [-]
  // problems, each naming the field (prefixed by who); empty when valid
  std::vector<std::string> validate(const std::string& who) const;
};

class Winch {
 public:
  explicit Winch(const WinchDef& def);  // def must be valid
  const WinchDef& def() const { return def_; }

  // the script's pay-out speed [m/s], used when no run is active (clamped to max_speed)
  void setSpeed(double speed);
  // heave compensation on or off (speed mode); switched on, it counts the tip's rise from the
  // tip height at the next update, on top of the offset it holds, so the length does not jump
  void setHeaveCompensation(bool on);
  bool heaveCompensation() const { return compensating_; }
  // advance to time t [s] with the crane tip at height tip_z [m] rising at tip_vz [m/s]; the
  // first call only sets the reference time and tip height
  void update(double t, double tip_z, double tip_vz);
  // constant-tension mode: advance to time t [s] with the wire's end points distance [m] apart,
  // for a wire of axial stiffness EA [N] on a crane of stiffness k0 [N/m]
  void holdTension(double t, double distance, double EA, double k0);

  double length() const { return drum_length_ + compensation_; }  // unstretched [m]
  double lengthRate() const { return drum_speed_ + compensation_rate_; }  // dL/dt [m/s]
  double paidOut() const { return length() - def_.length; }  // since the start [m]
  double drumSpeed() const { return drum_speed_; }           // [m/s]

 private:
  double targetSpeed(double t) const;
  // drum speed ramped towards target over dt, length advanced and held within the limits
  void drive(double target, double dt);

  WinchDef def_;
  double command_ = 0.0;
  double drum_length_, drum_speed_ = 0.0;
  double compensation_ = 0.0, compensation_rate_ = 0.0;
  double compensation_base_ = 0.0;  // offset held when compensation was last switched on [m]
  bool compensating_ = false, rereference_ = false;
  double t_ = 0.0, tip_z0_ = 0.0;
  double want_ = 0.0;  // constant-tension length of the last step [m]
  bool started_ = false;
};

}  // namespace moonpool::crane
