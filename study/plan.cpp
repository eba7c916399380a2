#include "study/plan.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/error.hpp"

namespace moonpool::study {

nlohmann::ordered_json caseToJson(const CaseDef& c) {
  using nlohmann::ordered_json;
  ordered_json params = ordered_json::array();
  for (const auto& [k, v] : c.params) params.push_back({k, v});
  return {{"id", c.id},
          {"scene", std::filesystem::absolute(c.scene).string()},
          {"overrides", c.overrides},
          {"seed", c.seed ? ordered_json(*c.seed) : ordered_json(nullptr)},
          {"cell", c.cell},
          {"params", params}};
}

CaseDef caseFromJson(const nlohmann::json& c) {
  CaseDef d;
  d.id = c.at("id").get<std::string>();
  d.scene = c.at("scene").get<std::string>();
  d.overrides = c.at("overrides").get<std::vector<std::string>>();
  if (!c.at("seed").is_null()) d.seed = c.at("seed").get<unsigned long long>();
  d.cell = c.at("cell").get<std::string>();
  for (const auto& kv : c.at("params")) d.params.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
  return d;
}

void writePlan(const std::filesystem::path& dir, const Plan& plan) {
  using nlohmann::ordered_json;
  ordered_json cases = ordered_json::array();
  for (const CaseDef& c : plan.cases) cases.push_back(caseToJson(c));
  const ordered_json j = {{"study_file", std::filesystem::absolute(plan.study_file).string()},
                          {"sets", plan.sets},
                          {"cases", cases}};
  std::filesystem::create_directories(dir);
  const auto tmp = dir / "study.json.tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(1) << "\n";
    if (!out) throw Error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, dir / "study.json");
}

Plan readPlan(const std::filesystem::path& dir) {
  const auto file = dir / "study.json";
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": not found: " + dir.string() + " is not a study folder");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    Plan p;
    p.study_file = j.at("study_file").get<std::string>();
    p.sets = j.at("sets").get<std::vector<std::string>>();
    for (const auto& c : j.at("cases")) p.cases.push_back(caseFromJson(c));
    return p;
  } catch (const std::exception& e) {
    throw Error(file.string() + ": unreadable: " + e.what());
  }
}

StudyLock::StudyLock(const std::filesystem::path& dir, bool wait) {
  std::filesystem::create_directories(dir);
  const auto file = dir / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error("cannot open " + file.string());
  if (flock(fd_, wait ? LOCK_EX : LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw Error(dir.string() + ": another moonpool process is running this study (lock " + file.string() + ")");
  }
}

StudyLock::~StudyLock() {
  if (fd_ >= 0) ::close(fd_);
}

bool StudyLock::busy(const std::filesystem::path& dir) {
  const auto file = dir / ".lock";
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

}  // namespace moonpool::study
