#pragma once
// The fixed-step loop Moonpool owns. One internal step, in this order and nowhere else:
//   1. clear every force accumulator and every body's added mass;
//   2. weight: m g at each centre of gravity (Bullet's own gravity is off);
//   3. force models, in the order they were added (hydrodynamics, couplings, ...): each reads
//      the state at t and fills its accumulators, and may add added mass;
//   4. controllers (stage Controllers), which see the state and may react to the forces so far;
//   5. health check of the forces: a NaN or infinite wrench stops the run naming body and source;
//   6. the World takes the summed wrenches, mapped through each body's effective inertia (this
//      also gives the synchronised velocities at t);
//   7. outputs at t when t is an output time (state, velocities, every accumulator);
//   8. one Bullet step of dt (contacts are solved there; their forces are read back after it),
//      then the observers (contact inspection, events);
//   9. health check of the state: non-finite or runaway position or velocity stops the run,
//      naming the body and its largest force source.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/channels.hpp"
#include "engine/forces.hpp"
#include "engine/results.hpp"
#include "engine/world.hpp"

namespace moonpool {

// Limits beyond which a run has gone numerically wrong.
struct HealthLimits {
  double max_speed = 300.0;          // [m/s]
  double max_angular_speed = 50.0;   // [rad/s]
  double max_distance = 1e6;         // from the world origin [m]
  std::vector<std::string> problems() const;
};

struct SimulationSettings {
  double dt = 0.01;               // internal step [s]
  double duration = 10.0;         // [s]
  double output_interval = 0.1;   // [s], a whole multiple of dt
  double gravity = 9.81;          // [m/s^2], acting along -z
  HealthLimits health;
  std::vector<std::string> problems() const;
};

enum class Stage { Forces, Controllers };

class Simulation {
 public:
  Simulation(const SimulationSettings& settings, const WorldSettings& world_settings);

  World& world() { return world_; }
  const World& world() const { return world_; }
  const SimulationSettings& settings() const { return settings_; }

  // Add bodies first, then models; the channel set is complete after finalize().
  void addModel(std::unique_ptr<ForceModel> model, Stage stage = Stage::Forces);
  // Per-step hook run after each Bullet step (contact inspection, event detection); it may
  // record events.
  using Observer = std::function<void(double t, std::vector<Event>& events)>;
  void addObserver(Observer observer) { observers_.push_back(std::move(observer)); }
  // events recorded since the last call (run() hands them to the output itself)
  std::vector<Event> takeEvents() { return std::exchange(events_, {}); }
  // An inspector watches after every step, after the observers (contacts, criteria).
  void addInspector(std::unique_ptr<Inspector> inspector) { inspectors_.push_back(std::move(inspector)); }
  // Create the accumulators and the standard channels (pose, velocities, every wrench), then
  // bind the inspectors to them; throws Error naming a channel an inspector cannot find.
  void finalize();
  ChannelSet& channels() { return channels_; }
  const ChannelSet& channels() const { return channels_; }

  // wrench of a named source on a body, last computed (summed over the models writing that
  // source); throws Error on an unknown source
  Wrench wrench(const std::string& source, BodyId body) const;
  const std::vector<ForceAccumulator>& accumulators() const { return accumulators_; }
  // sum of contact forces on each body during the last step
  const Wrench& contactWrench(BodyId body) const { return contact_[body.index]; }

  // Run to the end (or until stop becomes true), writing to out when given. Returns the status;
  // a health failure is a "stopped" status whose reason names the body and force source.
  using ProgressFn = std::function<void(double t, double wall)>;
  RunStatus run(RunOutput* out, const ProgressFn& progress = {}, const std::atomic<bool>* stop = nullptr);

  // the models' lines to draw (wires, slings), in W
  std::vector<std::vector<Vec3>> lines() const;
  // figures of every model and inspector for the summary; run_events: the run's events so far
  std::vector<SummaryItem> summaryItems(std::span<const Event> run_events) const;

  // Steps 1-4 at the current state and time without stepping: the summed wrench on each body
  // about its centre of gravity (the statics residual). Events the models record are dropped.
  std::span<const Wrench> evaluateWrenches();

  // Steps 1-9 once, without outputs; throws Error on a health failure.
  void step();
  double time() const { return static_cast<double>(steps_) * settings_.dt; }
  long steps() const { return steps_; }

 private:
  void computeForces();             // steps 1-4 and 6
  std::string checkForces() const;  // step 5: empty when healthy
  void advance();                   // step 8
  std::string checkState() const;   // step 9
  std::string largestSource(int body) const;

  SimulationSettings settings_;
  World world_;
  std::vector<std::unique_ptr<ForceModel>> models_;
  std::vector<Stage> stages_;
  std::vector<std::size_t> first_accumulator_;  // per model, into accumulators_
  std::vector<ForceAccumulator> accumulators_;  // [0] is weight
  std::vector<Wrench> total_;
  std::vector<Mat6> added_mass_;
  std::vector<AddedMassCoupling> couplings_;
  std::vector<Event> events_;  // of models and observers since the last hand-over to the output
  std::vector<Wrench> contact_;
  std::vector<Observer> observers_;
  std::vector<std::unique_ptr<Inspector>> inspectors_;
  ChannelSet channels_;
  long steps_ = 0;
  bool finalized_ = false;
};

}  // namespace moonpool
