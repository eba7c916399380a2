#include "hydro/bem/solve_cache.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "engine/error.hpp"
#include "engine/sha256.hpp"
#include "hydro/wamit_writer.hpp"

namespace moonpool::hydro::bem {

namespace {

namespace fs = std::filesystem;

// part of the key: a new version (when the solver's numbers change) makes old entries unused
constexpr const char* kCacheVersion = "moonpool-bem-cache 1";

// doubles as C99 hexadecimal floats ("%a"): exact in both directions
std::string hex(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// a name as one token: whitespace and '%' percent-encoded
std::string encoded(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '%' || std::isspace(static_cast<unsigned char>(c))) {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out.empty() ? "%" : out;  // a lone '%' is the empty name
}

std::string decoded(const std::string& s) {
  if (s == "%") return "";
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::strtol(s.substr(i + 1, 2).c_str(), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

class TextOut {
 public:
  TextOut& word(const std::string& w) {
    os_ << w << ' ';
    return *this;
  }
  TextOut& num(double v) { return word(hex(v)); }
  TextOut& integer(long long v) { return word(std::to_string(v)); }
  TextOut& line() {
    os_ << '\n';
    return *this;
  }
  TextOut& matrix(const char* name, const Eigen::MatrixXd& m) {
    word(name).integer(m.rows()).integer(m.cols()).line();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j) num(m(i, j));
      line();
    }
    return *this;
  }
  TextOut& cmatrix(const char* name, const Eigen::MatrixXcd& m) {
    word(name).integer(m.rows()).integer(m.cols()).line();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j) num(m(i, j).real()).num(m(i, j).imag());
      line();
    }
    return *this;
  }
  std::string text() const { return os_.str(); }

 private:
  std::ostringstream os_;
};

// tokens of a cache file; any mismatch marks the whole read failed
class TextIn {
 public:
  explicit TextIn(const fs::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) {
      ok_ = false;
      return;
    }
    std::ostringstream os;
    os << f.rdbuf();
    in_.str(os.str());
  }
  bool ok() const { return ok_; }
  std::string word() {
    std::string w;
    if (!(in_ >> w)) ok_ = false;
    return w;
  }
  void expect(const std::string& w) {
    if (word() != w) ok_ = false;
  }
  double num() {
    const std::string w = word();
    if (!ok_) return 0.0;
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size()) ok_ = false;
    return v;
  }
  long long integer() {
    const std::string w = word();
    if (!ok_) return 0;
    char* end = nullptr;
    const long long v = std::strtoll(w.c_str(), &end, 10);
    if (end != w.c_str() + w.size() || v < 0 || v > 1000000) ok_ = false;
    return v;
  }
  Eigen::MatrixXd matrix(const char* name) {
    expect(name);
    const auto r = integer(), c = integer();
    if (!ok_ || r * c > 100000000) return {};
    Eigen::MatrixXd m(r, c);
    for (Eigen::Index i = 0; i < r && ok_; ++i)
      for (Eigen::Index j = 0; j < c; ++j) m(i, j) = num();
    return m;
  }
  Eigen::MatrixXcd cmatrix(const char* name) {
    expect(name);
    const auto r = integer(), c = integer();
    if (!ok_ || r * c > 100000000) return {};
    Eigen::MatrixXcd m(r, c);
    for (Eigen::Index i = 0; i < r && ok_; ++i) {
      for (Eigen::Index j = 0; j < c; ++j) {
        const double re = num();
        m(i, j) = {re, num()};
      }
    }
    return m;
  }

 private:
  std::istringstream in_;
  bool ok_ = true;
};

void writeAtomically(const fs::path& path, const std::string& text) {
  fs::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(tmp.string() + ": cannot write");
    out << text;
    out.flush();
    if (!out) throw Error(tmp.string() + ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw Error(path.string() + ": cannot rename the finished file into place: " + ec.message());
}

fs::path frequencyPath(const fs::path& folder, std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frequency_%03zu.txt", i);
  return folder / buf;
}

void addVec(TextOut& t, const Vec3& v) { t.num(v.x()).num(v.y()).num(v.z()); }
Vec3 readVec(TextIn& t) {
  const double x = t.num(), y = t.num();
  return {x, y, t.num()};
}

}  // namespace

std::string solveKey(const std::vector<BemBody>& bodies, const SolveSettings& settings,
                     const std::vector<double>& omegas, const std::vector<double>& headings) {
  TextOut t;
  t.word(kCacheVersion).line();
  t.word("settings").num(settings.rho).num(settings.g).num(settings.depth).integer(settings.use_symmetry ? 1 : 0).line();
  for (const BemBody& b : bodies) {
    t.word("body").word(encoded(b.mesh.name)).num(b.mass);
    addVec(t, b.p_ref);
    addVec(t, b.p_cog);
    t.integer(static_cast<long long>(b.mesh.panels.size())).line();
    for (const Panel& p : b.mesh.panels) {
      for (const Vec3& v : p.vertices) addVec(t, v);
      t.integer(p.lid ? 1 : 0);
      if (p.free_surface) t.word("damping_lid").num(p.epsilon);
      t.line();
    }
  }
  t.word("omegas");
  for (double w : omegas) t.num(w);
  t.line().word("headings");
  for (double h : headings) t.num(h);
  return sha256Hex(t.line().text());
}

void writeFrequencyFile(const fs::path& path, const FrequencyResult& r) {
  TextOut t;
  t.word("moonpool-bem-frequency").integer(1).line();
  t.word("omega").num(r.omega).line();
  t.matrix("A", r.added_mass).matrix("B", r.damping);
  t.cmatrix("X", r.excitation).cmatrix("FK", r.froude_krylov).cmatrix("H", r.haskind);
  t.word("end").line();
  writeAtomically(path, t.text());
}

std::optional<FrequencyResult> readFrequencyFile(const fs::path& path) {
  TextIn t(path);
  t.expect("moonpool-bem-frequency");
  t.expect("1");
  FrequencyResult r;
  t.expect("omega");
  r.omega = t.num();
  r.added_mass = t.matrix("A");
  r.damping = t.matrix("B");
  r.excitation = t.cmatrix("X");
  r.froude_krylov = t.cmatrix("FK");
  r.haskind = t.cmatrix("H");
  t.expect("end");
  if (!t.ok()) return std::nullopt;
  return r;
}

void writeDatabaseFile(const fs::path& path, const HydroDatabase& db) {
  TextOut t;
  t.word("moonpool-hydro-database").integer(1).line();
  t.word("source").word(encoded(db.source)).line();
  t.word("constants").num(db.rho).num(db.g).num(db.ulen).num(db.water_depth).line();
  t.word("bodies").integer(db.bodyCount()).line();
  for (const BodyInfo& b : db.bodies) {
    t.word("body").word(encoded(b.name)).integer(b.dof_offset).integer(b.dof_count);
    addVec(t, b.p_WR);
    t.num(b.volume);
    addVec(t, b.p_RB);
    addVec(t, b.p_RG);
    t.integer(b.has_volume ? 1 : 0).line();
  }
  t.word("omega").integer(static_cast<long long>(db.omega.size()));
  for (double w : db.omega) t.num(w);
  t.line().word("headings").integer(static_cast<long long>(db.headings.size()));
  for (double h : db.headings) t.num(h);
  t.line();
  for (std::size_t k = 0; k < db.omega.size(); ++k) t.matrix("A", db.added_mass[k]).matrix("B", db.damping[k]);
  t.word("a0").integer(db.has_a0 ? 1 : 0).line().matrix("M", db.has_a0 ? db.a0 : Eigen::MatrixXd());
  t.word("ainf").integer(db.has_ainf ? 1 : 0).line().matrix("M", db.has_ainf ? db.ainf : Eigen::MatrixXd());
  t.word("stiffness").integer(db.has_stiffness ? 1 : 0).line().matrix("M", db.has_stiffness ? db.stiffness : Eigen::MatrixXd());
  t.word("excitation").integer(db.has_excitation ? 1 : 0).line();
  if (db.has_excitation)
    for (const auto& x : db.excitation) t.cmatrix("X", x);
  t.word("end").line();
  writeAtomically(path, t.text());
}

std::optional<HydroDatabase> readDatabaseFile(const fs::path& path) {
  TextIn t(path);
  t.expect("moonpool-hydro-database");
  t.expect("1");
  HydroDatabase db;
  t.expect("source");
  db.source = decoded(t.word());
  t.expect("constants");
  db.rho = t.num();
  db.g = t.num();
  db.ulen = t.num();
  db.water_depth = t.num();
  t.expect("bodies");
  const auto nb = t.integer();
  for (long long b = 0; b < nb && t.ok(); ++b) {
    BodyInfo info;
    t.expect("body");
    info.name = decoded(t.word());
    info.dof_offset = static_cast<int>(t.integer());
    info.dof_count = static_cast<int>(t.integer());
    info.p_WR = readVec(t);
    info.volume = t.num();
    info.p_RB = readVec(t);
    info.p_RG = readVec(t);
    info.has_volume = t.integer() == 1;
    db.bodies.push_back(info);
  }
  t.expect("omega");
  const auto nw = t.integer();
  for (long long k = 0; k < nw && t.ok(); ++k) db.omega.push_back(t.num());
  t.expect("headings");
  const auto nh = t.integer();
  for (long long k = 0; k < nh && t.ok(); ++k) db.headings.push_back(t.num());
  for (long long k = 0; k < nw && t.ok(); ++k) {
    db.added_mass.push_back(t.matrix("A"));
    db.damping.push_back(t.matrix("B"));
  }
  auto flagged = [&](const char* name, bool& flag, Eigen::MatrixXd& m) {
    t.expect(name);
    flag = t.integer() == 1;
    m = t.matrix("M");
  };
  flagged("a0", db.has_a0, db.a0);
  flagged("ainf", db.has_ainf, db.ainf);
  flagged("stiffness", db.has_stiffness, db.stiffness);
  t.expect("excitation");
  db.has_excitation = t.integer() == 1;
  if (db.has_excitation)
    for (long long k = 0; k < nw && t.ok(); ++k) db.excitation.push_back(t.cmatrix("X"));
  t.expect("end");
  if (!t.ok() || !db.validate().empty()) return std::nullopt;
  return db;
}

CachedSolve solveCached(const std::vector<BemBody>& bodies, const SolveSettings& settings,
                        const std::vector<double>& omegas, const std::vector<double>& headings,
                        const fs::path& cache_dir, const CacheProgressFn& progress, const std::atomic<bool>* stop) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  if (bodies.empty()) throw Error("solve: no body");
  const auto problems = settings.validate();
  if (!problems.empty()) throw Error("solve settings: " + problems.front());
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    if (!(omegas[i] > 0.0 && std::isfinite(omegas[i]))) throw Error("solve: omega " + std::to_string(omegas[i]) + " rad/s must be finite and > 0");
    for (std::size_t j = 0; j < i; ++j)
      if (omegas[j] == omegas[i]) throw Error("solve: omega " + std::to_string(omegas[i]) + " rad/s given twice");
  }
  for (double h : headings)
    if (!std::isfinite(h)) throw Error("solve: headings must be finite");

  CachedSolve out;
  out.folder = cache_dir / solveKey(bodies, settings, omegas, headings);
  std::error_code ec;
  fs::create_directories(out.folder, ec);
  if (ec) throw Error(out.folder.string() + ": cannot create the cache folder: " + ec.message());
  const fs::path db_path = out.folder / "database.txt";
  const fs::path stem = out.folder / "hydro";
  auto wamitFiles = [&] {
    WamitFiles f;
    for (auto [ext, target] : {std::pair{".1", &f.radiation}, {".3", &f.excitation}, {".hst", &f.hydrostatics}, {".out", &f.out}}) {
      fs::path p = stem;
      p += ext;
      if (fs::exists(p)) *target = p;
    }
    return f;
  };

  // a finished solve: the database as it was
  if (auto db = readDatabaseFile(db_path)) {
    out.database = std::move(*db);
    out.wamit = wamitFiles();
    if (out.wamit.radiation.empty() || out.wamit.out.empty()) out.wamit = writeWamit(out.database, stem);
    out.complete = true;
    return out;
  }

  const int ndof = 6 * static_cast<int>(bodies.size());
  std::vector<std::optional<FrequencyResult>> results(omegas.size());
  CacheProgress p;
  p.total = static_cast<int>(omegas.size());
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    auto r = readFrequencyFile(frequencyPath(out.folder, i));
    const bool fits = r && r->omega == omegas[i] && r->added_mass.rows() == ndof && r->added_mass.cols() == ndof &&
                      r->excitation.cols() == static_cast<Eigen::Index>(headings.size());
    if (fits) {
      results[i] = std::move(r);
      ++p.cached;
    }
  }
  p.done = p.cached;
  if (progress) progress(p);

  const Solver solver(bodies, settings);
  double solve_time = 0.0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    if (results[i]) continue;
    if (stop && stop->load()) return out;
    const double t0 = elapsed();
    FrequencyResult r = solver.solve(omegas[i], headings);
    writeFrequencyFile(frequencyPath(out.folder, i), r);
    results[i] = std::move(r);
    solve_time += elapsed() - t0;
    ++out.solved;
    ++p.done;
    p.omega = omegas[i];
    p.elapsed = elapsed();
    p.remaining = solve_time / out.solved * (p.total - p.done);
    if (progress) progress(p);
  }
  if (stop && stop->load()) return out;

  std::vector<FrequencyResult> all;
  for (auto& r : results) all.push_back(std::move(*r));
  out.database = makeDatabase(solver, all, headings);
  // the WAMIT set first, the database file last: its presence marks the solve finished
  out.wamit = writeWamit(out.database, stem);
  writeDatabaseFile(db_path, out.database);
  out.complete = true;
  return out;
}

fs::path defaultCacheDir() {
  if (const char* m = std::getenv("MOONPOOL_CACHE"); m && *m) return fs::path(m) / "bem";
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "moonpool" / "bem";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "moonpool" / "bem";
  return fs::path(".moonpool-cache") / "bem";
}

std::vector<double> resolvedFrequencies(const std::vector<double>& omegas, const std::vector<BemBody>& bodies, double g,
                                        std::string* skipped) {
  double limit = std::numeric_limits<double>::infinity();
  double radius = 0.0;
  for (const BemBody& b : bodies) {
    const double r = checkMesh(b.mesh, 0.0, g).max_panel_radius;
    if (resolvedOmega(r, g) < limit) {
      limit = resolvedOmega(r, g);
      radius = r;
    }
  }
  std::vector<double> kept;
  for (double w : omegas)
    if (w <= limit) kept.push_back(w);
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "%zu of %zu frequencies lie above %.3g rad/s, the highest the panels resolve (largest panel radius "
                "%.3g m, at most an eighth of the wavelength)",
                omegas.size() - kept.size(), omegas.size(), limit, radius);
  if (kept.empty()) throw Error(std::string(buf) + ": no frequency left; use finer panels or lower frequencies");
  if (skipped) *skipped = kept.size() < omegas.size() ? std::string(buf) + ": not solved" : std::string();
  return kept;
}

}  // namespace moonpool::hydro::bem
