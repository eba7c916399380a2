#include "engine/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/error.hpp"

namespace moonpool {
namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool isWholeMultiple(double a, double b) {
  const double r = a / b;
  return std::abs(r - std::round(r)) < 1e-9 * std::max(1.0, r) && std::round(r) >= 1.0;
}

}  // namespace

std::vector<std::string> HealthLimits::problems() const {
  std::vector<std::string> out;
  if (!(max_speed > 0.0)) out.push_back("max_speed: must be > 0");
  if (!(max_angular_speed > 0.0)) out.push_back("max_angular_speed: must be > 0");
  if (!(max_distance > 0.0)) out.push_back("max_distance: must be > 0");
  return out;
}

std::vector<std::string> SimulationSettings::problems() const {
  std::vector<std::string> out;
  if (!(dt > 0.0)) out.push_back("dt: must be > 0");
  if (!(duration > 0.0)) out.push_back("duration: must be > 0");
  if (dt > 0.0 && duration > 0.0 && !isWholeMultiple(duration, dt))
    out.push_back("duration: must be a whole multiple of dt");
  if (!(output_interval > 0.0)) out.push_back("output_interval: must be > 0");
  else if (dt > 0.0 && !isWholeMultiple(output_interval, dt))
    out.push_back("output_interval: must be a whole multiple of dt (" + fmt(dt) + " s)");
  if (!(gravity >= 0.0)) out.push_back("gravity: must be >= 0");
  for (const auto& p : health.problems()) out.push_back("health." + p);
  return out;
}

Simulation::Simulation(const SimulationSettings& settings, const WorldSettings& world_settings)
    : settings_(settings), world_(world_settings) {
  if (const auto p = settings.problems(); !p.empty()) throw Error("simulation: " + p.front());
}

void Simulation::addModel(std::unique_ptr<ForceModel> model, Stage stage) {
  models_.push_back(std::move(model));
  stages_.push_back(stage);
}

void Simulation::finalize() {
  const int n = world_.bodyCount();
  accumulators_.emplace_back("weight", n);
  first_accumulator_.assign(models_.size(), 0);
  // forces first, then controllers, each group in the order added
  for (Stage stage : {Stage::Forces, Stage::Controllers}) {
    for (std::size_t m = 0; m < models_.size(); ++m) {
      if (stages_[m] != stage) continue;
      first_accumulator_[m] = accumulators_.size();
      for (const std::string& s : models_[m]->sources()) accumulators_.emplace_back(s, n);
    }
  }
  total_.assign(n, Wrench{});
  added_mass_.assign(n, Mat6::Zero());
  contact_.assign(n, Wrench{});

  for (int i = 0; i < n; ++i) {
    const BodyId id{i};
    const BodyInfo& info = world_.info(id);
    if (info.kind != BodyKind::Dynamic) continue;
    const std::string& b = info.name;
    const char* xyz[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      channels_.add(b + "." + xyz[k], "m", std::string("position of the body origin, ") + xyz[k] + " in W",
                    [this, id, k] { return world_.X_WB(id).translation()[k]; });
    const char* rpy[] = {"roll", "pitch", "yaw"};
    for (int k = 0; k < 3; ++k)
      channels_.add(b + "." + rpy[k], "rad", std::string(rpy[k]) + " of B in W (z-y'-x'' angles)",
                    [this, id, k] { return rpyFromRotation(world_.X_WB(id).linear())[k]; });
    for (int k = 0; k < 3; ++k)
      channels_.add(b + ".v" + xyz[k], "m/s", std::string("velocity of the centre of gravity, ") + xyz[k] + " in W",
                    [this, id, k] { return world_.velocityOut(id)[k]; });
    for (int k = 0; k < 3; ++k)
      channels_.add(b + ".w" + xyz[k], "rad/s", std::string("angular velocity, ") + xyz[k] + " in W",
                    [this, id, k] { return world_.angularVelocityOut(id)[k]; });
    // one channel per source: models of the same kind (two databases' radiation) add up
    std::vector<std::string> sources;
    for (const ForceAccumulator& a : accumulators_)
      if (std::find(sources.begin(), sources.end(), a.source()) == sources.end()) sources.push_back(a.source());
    for (const std::string& src : sources) {
      for (int k = 0; k < 3; ++k)
        channels_.add(b + "." + src + ".f" + xyz[k], "N", src + " force, " + xyz[k] + " in W",
                      [this, src, id, k] { return wrench(src, id).F_W[k]; });
      for (int k = 0; k < 3; ++k)
        channels_.add(b + "." + src + ".m" + xyz[k], "N m",
                      src + " moment about the centre of gravity, " + xyz[k] + " in W",
                      [this, src, id, k] { return wrench(src, id).M_W[k]; });
    }
    for (int k = 0; k < 3; ++k)
      channels_.add(b + ".contact.f" + xyz[k], "N", std::string("contact force of the last step, ") + xyz[k] + " in W",
                    [this, i, k] { return contact_[i].F_W[k]; });
  }
  for (const auto& m : models_) m->addChannels(channels_);
  for (const auto& i : inspectors_) i->addChannels(channels_);
  for (const auto& i : inspectors_)
    if (const auto missing = i->bind(channels_); !missing.empty())
      throw Error(missing.front());
  finalized_ = true;
}

Wrench Simulation::wrench(const std::string& source, BodyId body) const {
  Wrench sum;
  bool found = false;
  for (const ForceAccumulator& a : accumulators_) {
    if (a.source() != source) continue;
    sum += a[body.index];
    found = true;
  }
  if (!found) throw Error("no force source named '" + source + "'");
  return sum;
}

void Simulation::computeForces() {
  const int n = world_.bodyCount();
  for (ForceAccumulator& a : accumulators_) a.clear();
  for (Mat6& A : added_mass_) A.setZero();
  couplings_.clear();

  ForceAccumulator& weight = accumulators_[0];
  for (int i = 0; i < n; ++i) {
    const BodyInfo& info = world_.info(BodyId{i});
    if (info.kind != BodyKind::Dynamic) continue;
    weight.add(i, Wrench{Vec3(0, 0, -info.mass.mass * settings_.gravity), Vec3::Zero()});
  }

  const StepContext ctx{world_, time(), settings_.dt, added_mass_, couplings_, events_};
  for (Stage stage : {Stage::Forces, Stage::Controllers}) {
    for (std::size_t m = 0; m < models_.size(); ++m) {
      if (stages_[m] != stage) continue;
      const std::size_t count = models_[m]->sources().size();
      std::span<ForceAccumulator> out(accumulators_.data() + first_accumulator_[m], count);
      models_[m]->compute(ctx, out);
    }
  }
  for (int i = 0; i < n; ++i) {
    total_[i] = Wrench{};
    for (const ForceAccumulator& a : accumulators_) total_[i] += a[i];
  }
}

std::string Simulation::checkForces() const {
  for (const ForceAccumulator& a : accumulators_)
    for (int i = 0; i < a.bodyCount(); ++i)
      if (!finite(a[i].F_W) || !finite(a[i].M_W))
        return "t = " + fmt(time()) + " s: body '" + world_.info(BodyId{i}).name + "': force '" +
               a.source() + "' is not finite (F = [" + fmt(a[i].F_W.x()) + ", " + fmt(a[i].F_W.y()) +
               ", " + fmt(a[i].F_W.z()) + "] N)";
  return {};
}

std::string Simulation::largestSource(int body) const {
  const ForceAccumulator* big = &accumulators_[0];
  for (const ForceAccumulator& a : accumulators_)
    if (a[body].F_W.norm() > (*big)[body].F_W.norm()) big = &a;
  return "the largest force was '" + big->source() + "' at " + fmt((*big)[body].F_W.norm()) + " N";
}

std::string Simulation::checkState() const {
  const HealthLimits& h = settings_.health;
  for (int i = 0; i < world_.bodyCount(); ++i) {
    const BodyId id{i};
    if (world_.info(id).kind != BodyKind::Dynamic) continue;
    const Vec3 p = world_.p_WCg(id), v = world_.velocity(id), w = world_.angularVelocity(id);
    std::string what;
    if (!finite(p) || !finite(v) || !finite(w)) what = "its state is not finite";
    else if (v.norm() > h.max_speed) what = "its speed " + fmt(v.norm()) + " m/s exceeds " + fmt(h.max_speed) + " m/s";
    else if (w.norm() > h.max_angular_speed)
      what = "its angular speed " + fmt(w.norm()) + " rad/s exceeds " + fmt(h.max_angular_speed) + " rad/s";
    else if (p.norm() > h.max_distance) what = "it is " + fmt(p.norm()) + " m from the origin";
    if (!what.empty())
      return "t = " + fmt(time()) + " s: body '" + world_.info(id).name + "': " + what + "; " +
             largestSource(i);
  }
  return {};
}

void Simulation::advance() {
  world_.step(settings_.dt);
  ++steps_;
  for (Wrench& c : contact_) c = Wrench{};
  for (const ContactReport& r : world_.contacts()) {
    contact_[r.a.index].F_W += r.F_a_W;
    contact_[r.b.index].F_W -= r.F_a_W;
  }
  for (const auto& obs : observers_) obs(time(), events_);
  for (const auto& i : inspectors_) i->observe(time(), events_);
}

std::span<const Wrench> Simulation::evaluateWrenches() {
  if (!finalized_) finalize();
  computeForces();
  events_.clear();
  return total_;
}

void Simulation::step() {
  if (!finalized_) finalize();
  computeForces();
  if (auto err = checkForces(); !err.empty()) throw Error(err);
  world_.applyWrenches(total_, added_mass_, couplings_);
  advance();
  if (auto err = checkState(); !err.empty()) throw Error(err);
}

std::vector<std::vector<Vec3>> Simulation::lines() const {
  std::vector<std::vector<Vec3>> out;
  for (const auto& m : models_) m->lines(world_, out);
  return out;
}

std::vector<SummaryItem> Simulation::summaryItems(std::span<const Event> run_events) const {
  std::vector<SummaryItem> items;
  for (const auto& m : models_) m->summarize(items);
  for (const auto& i : inspectors_) i->summarize(items, run_events);
  return items;
}

RunStatus Simulation::run(RunOutput* out, const ProgressFn& progress, const std::atomic<bool>* stop) {
  if (!finalized_) finalize();
  using clock = std::chrono::steady_clock;
  const auto wall0 = clock::now();
  auto wall = [&] { return std::chrono::duration<double>(clock::now() - wall0).count(); };
  const long n_steps = std::lround(settings_.duration / settings_.dt);
  const long out_every = std::lround(settings_.output_interval / settings_.dt);

  RunStatus status;
  auto halt = [&](const std::string& reason) {
    status.state = "stopped";
    status.reason = reason;
    if (out) out->addEvent(Event{time(), "stopped", "run", reason, {}});
  };
  if (out) out->writeSummary(status);
  double last_summary = 0.0;
  for (;;) {
    computeForces();
    if (auto err = checkForces(); !err.empty()) {
      halt(err);
      break;
    }
    world_.applyWrenches(total_, added_mass_, couplings_);
    if (out)
      for (Event& e : takeEvents()) out->addEvent(std::move(e));
    if (out && steps_ % out_every == 0) {
      try {
        out->writeRow(time());
      } catch (const Error& e) {  // disk full: stop, keeping the rows written
        halt(e.what());
        break;
      }
    }
    if (steps_ >= n_steps) {
      status.state = "completed";
      break;
    }
    if (stop && stop->load()) {
      halt("interrupted at t = " + fmt(time()) + " s");
      break;
    }
    advance();
    if (auto err = checkState(); !err.empty()) {
      halt(err);
      break;
    }
    const double w = wall();
    if (progress) progress(time(), w);
    if (out && w - last_summary > 5.0) {
      // a periodic summary, so that a killed run still says how far it got
      last_summary = w;
      status.simulated_time = time();
      status.steps = steps_;
      status.wall_time = w;
      try {
        out->writeSummary(status, summaryItems(out->events()));
      } catch (const Error& e) {  // disk full: stop; the final summary says why if it can
        halt(e.what());
        break;
      }
    }
  }
  status.simulated_time = time();
  status.steps = steps_;
  status.wall_time = wall();
  if (out) out->writeSummary(status, summaryItems(out->events()));
  return status;
}

}  // namespace moonpool
