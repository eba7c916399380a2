#pragma once
// A study folder's plan and lock. DIR/study.json records what the study is (its file, the
// command's --set overrides) and every case (id, scene, overrides, seed, params), so `study
// status`, a Slurm array task and the collect step read the folder without the command line.
// DIR/.lock is held (flock) by the one process running or collecting the study.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/matrix.hpp"

namespace moonpool::study {

struct Plan {
  std::filesystem::path study_file;
  std::vector<std::string> sets;  // the command's --set
  std::vector<CaseDef> cases;
};

void writePlan(const std::filesystem::path& dir, const Plan& plan);
// one case as study.json records it, and back (the scene made absolute); fromJson throws
// nlohmann::json's exceptions on a malformed record
nlohmann::ordered_json caseToJson(const CaseDef& c);
CaseDef caseFromJson(const nlohmann::json& j);
// throws Error when DIR holds no readable study.json
Plan readPlan(const std::filesystem::path& dir);

// An exclusive lock on DIR/.lock, released on destruction (or when the process dies).
class StudyLock {
 public:
  // wait: block until free; otherwise throws Error when another process holds it
  StudyLock(const std::filesystem::path& dir, bool wait = false);
  ~StudyLock();
  StudyLock(const StudyLock&) = delete;
  StudyLock& operator=(const StudyLock&) = delete;
  // true when some process holds DIR's lock now (a study runs there)
  static bool busy(const std::filesystem::path& dir);

 private:
  int fd_ = -1;
};

}  // namespace moonpool::study
