#include "crane/mating.hpp"

#include <cmath>
#include <cstdio>

#include "engine/error.hpp"

namespace moonpool::crane {

std::vector<std::string> MatingDef::validate() const {
  std::vector<std::string> out;
  if (name.empty() || name.find_first_of(".,") != std::string::npos)
    out.push_back("name: must be non-empty, without '.' or ','");
  if (body_a.empty()) out.push_back("body_a: must name the lowered body");
  if (body_b.empty()) out.push_back("body_b: must name the receiving body");
  if (!body_a.empty() && body_a == body_b) out.push_back("body_b: must differ from body_a");
  if (!p_AM.allFinite()) out.push_back("point_a: must be finite [m]");
  if (!p_BM.allFinite()) out.push_back("point_b: must be finite [m]");
  if (contact_channels.empty()) out.push_back("contact_channels: must name at least one force channel");
  if (!(contact_force >= 0.0) || !std::isfinite(contact_force)) out.push_back("contact_force: must be >= 0 [N]");
  if (!(from_time >= 0.0) || !std::isfinite(from_time)) out.push_back("from: must be >= 0 [s]");
  return out;
}

MatingMonitor::MatingMonitor(const World& world, MatingDef def) : world_(world), def_(std::move(def)) {
  const auto problems = def_.validate();
  if (!problems.empty()) throw Error("mating: " + problems.front());
  a_ = world_.find(def_.body_a);
  b_ = world_.find(def_.body_b);
  if (a_.index < 0) throw Error("mating: body_a: no body named '" + def_.body_a + "'");
  if (b_.index < 0) throw Error("mating: body_b: no body named '" + def_.body_b + "'");
}

Vec3 MatingMonitor::relativePosition() const {
  return world_.X_WB(a_) * def_.p_AM - world_.X_WB(b_) * def_.p_BM;
}

Vec3 MatingMonitor::relativeVelocity() const {
  return world_.velocityAt(a_, world_.X_WB(a_) * def_.p_AM) - world_.velocityAt(b_, world_.X_WB(b_) * def_.p_BM);
}

double MatingMonitor::contactForce() const {
  double sum = 0.0;
  for (const auto& read : contact_reads_) sum += read();
  return sum;
}

std::vector<std::string> MatingMonitor::bind(const ChannelSet& channels) {
  std::vector<std::string> missing;
  auto find = [&channels](const std::string& name) -> std::function<double()> {
    for (const Channel& c : channels.all())
      if (c.name == name) return c.read;
    return {};
  };
  contact_reads_.clear();
  for (const std::string& name : def_.contact_channels) {
    auto read = find(name);
    if (read) contact_reads_.push_back(std::move(read));
    else missing.push_back("mating '" + def_.name + "': contact_channels: no output channel named '" + name + "'");
  }
  paid_out_read_ = {};
  if (!def_.paid_out_channel.empty()) {
    paid_out_read_ = find(def_.paid_out_channel);
    if (!paid_out_read_)
      missing.push_back("mating '" + def_.name + "': paid_out_channel: no output channel named '" +
                        def_.paid_out_channel + "'");
  }
  return missing;
}

void MatingMonitor::addChannels(ChannelSet& channels) const {
  const std::string& n = def_.name;
  const std::string of = " of " + def_.body_a + "'s mating point from " + def_.body_b + "'s, in W";
  channels.add(n + ".surge", "m", "relative x" + of, [this] { return relativePosition().x(); });
  channels.add(n + ".sway", "m", "relative y" + of, [this] { return relativePosition().y(); });
  channels.add(n + ".heave", "m", "relative z" + of, [this] { return relativePosition().z(); });
  channels.add(n + ".heave_velocity", "m/s", "relative vertical velocity" + of + " (mid-step)",
               [this] { return relativeVelocity().z(); });
  channels.add(n + ".contact_force", "N", "sum of the contact channels between " + def_.body_a + " and " + def_.body_b,
               [this] { return contactForce(); });
  channels.add(n + ".in_contact", "-", "1 while the contact force exceeds contact_force, else 0",
               [this] { return in_contact_ ? 1.0 : 0.0; });
}

void MatingMonitor::observe(double t_end, std::vector<Event>& events) {
  // the contact channels hold the forces computed at the start of the step that ended at t_end:
  // an onset is stamped with that time, as the couplings stamp their contact events
  const double t = t_prev_;
  t_prev_ = t_end;
  const Vec3 rel = relativePosition();
  const double force = contactForce();
  const bool touching = force > def_.contact_force;
  if (touching && !in_contact_) {
    // an onset of contact: the first impact, or a re-impact after a separation
    ++result_.impacts;
    result_.reimpact_end_time = t;
    if (result_.impacts == 1) {
      result_.first_impact_time = t;
      heave_at_impact_ = rel.z();
      result_.max_heave_after_impact = 0.0;
      if (paid_out_read_) result_.paid_out_at_first_impact = paid_out_read_();
    }
    result_.reimpact_duration = t - result_.first_impact_time;
    const double vz = relativeVelocity().z();
    char detail[160];
    std::snprintf(detail, sizeof detail, "%s %s %s at %.3g m/s relative heave velocity", def_.body_a.c_str(),
                  result_.impacts == 1 ? "first lands on" : "lands again on", def_.body_b.c_str(), vz);
    Event e{t, result_.impacts == 1 ? "mating_impact" : "mating_reimpact", def_.name, detail,
            {{"relative_heave_velocity_m_s", vz}, {"relative_surge_m", rel.x()}, {"relative_sway_m", rel.y()}}};
    if (result_.impacts == 1 && paid_out_read_) e.values.emplace_back("paid_out_m", result_.paid_out_at_first_impact);
    events.push_back(std::move(e));
  }
  in_contact_ = touching;
  if (result_.impacts > 0) result_.max_heave_after_impact = std::max(result_.max_heave_after_impact, rel.z() - heave_at_impact_);
  if (t >= def_.from_time) {
    result_.max_surge = std::max(result_.max_surge, std::abs(rel.x()));
    result_.max_sway = std::max(result_.max_sway, std::abs(rel.y()));
    result_.max_heave_velocity = std::max(result_.max_heave_velocity, std::abs(relativeVelocity().z()));
    result_.max_contact_force = std::max(result_.max_contact_force, force);
  }
}

void MatingMonitor::summarize(std::vector<SummaryItem>& out, std::span<const Event>) const {
  const std::string& s = def_.name;
  const Result& r = result_;
  out.push_back(SummaryItem{"mating", s, "first_impact_time_s", r.first_impact_time, {}});
  out.push_back(SummaryItem{"mating", s, "reimpact_end_time_s", r.reimpact_end_time, {}});
  out.push_back(SummaryItem{"mating", s, "reimpact_duration_s", r.reimpact_duration, {}});
  out.push_back(SummaryItem{"mating", s, "impacts", static_cast<double>(r.impacts), {}});
  out.push_back(SummaryItem{"mating", s, "paid_out_at_first_impact_m", r.paid_out_at_first_impact, {}});
  out.push_back(SummaryItem{"mating", s, "max_relative_heave_after_impact_m", r.max_heave_after_impact, {}});
  out.push_back(SummaryItem{"mating", s, "max_relative_surge_m", r.max_surge, {}});
  out.push_back(SummaryItem{"mating", s, "max_relative_sway_m", r.max_sway, {}});
  out.push_back(SummaryItem{"mating", s, "max_relative_heave_velocity_m_s", r.max_heave_velocity, {}});
  out.push_back(SummaryItem{"mating", s, "max_contact_force_N", r.max_contact_force, {}});
}

}  // namespace moonpool::crane
