#include "hydro/wamit_writer.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "engine/error.hpp"

namespace moonpool::hydro {

namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// e(i) of the dimensionalisation: 1 for rotations (modes 4..6 of a body)
int rotational(const HydroDatabase& db, int dof) {
  for (const BodyInfo& b : db.bodies) {
    const int q = dof - b.dof_offset;
    if (q >= 0 && q < b.dof_count) return (q >= 3 && q <= 5) ? 1 : 0;
  }
  return 0;
}

class File {
 public:
  File(fs::path path, const char* title) : path_(std::move(path)), f_(std::fopen(path_.string().c_str(), "w")) {
    if (!f_) throw Error(path_.string() + ": cannot write");
    std::fprintf(f_, " Moonpool -- WAMIT-format %s -- %s\n", title, path_.filename().string().c_str());
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File() {
    if (f_) std::fclose(f_);
  }
  std::FILE* get() { return f_; }
  fs::path close() {
    const bool failed = std::ferror(f_) != 0;
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0 || failed) throw Error(path_.string() + ": write failed");
    return path_;
  }

 private:
  fs::path path_;
  std::FILE* f_;
};

fs::path withExtension(const fs::path& stem, const char* ext) {
  fs::path p = stem;
  p += ext;
  return p;
}

fs::path writeRadiation(const HydroDatabase& db, const fs::path& stem) {
  const int n = db.dofCount();
  const double L = db.ulen;
  auto scale = [&](int i, int j) { return db.rho * std::pow(L, 3 + rotational(db, i) + rotational(db, j)); };
  // the entries non-zero anywhere, written for every period
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> used = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(n, n, false);
  auto mark = [&](const Eigen::MatrixXd& m) { used = used || (m.array() != 0.0); };
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    mark(db.added_mass[k]);
    mark(db.damping[k]);
  }
  if (db.has_a0) mark(db.a0);
  if (db.has_ainf) mark(db.ainf);
  File f(withExtension(stem, ".1"), "added mass and damping");
  auto limit = [&](double per, const Eigen::MatrixXd& a) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (used(i, j)) std::fprintf(f.get(), " %13.6E %5d %5d %13.6E\n", per, i + 1, j + 1, a(i, j) / scale(i, j));
  };
  if (db.has_a0) limit(-1.0, db.a0);
  if (db.has_ainf) limit(0.0, db.ainf);
  // ascending period, as WAMIT runs are usually given
  for (std::size_t k = db.omega.size(); k-- > 0;) {
    const double w = db.omega[k];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (used(i, j))
          std::fprintf(f.get(), " %13.6E %5d %5d %13.6E %13.6E\n", 2.0 * kPi / w, i + 1, j + 1,
                       db.added_mass[k](i, j) / scale(i, j), db.damping[k](i, j) / (scale(i, j) * w));
  }
  return f.close();
}

fs::path writeExcitation(const HydroDatabase& db, const fs::path& stem) {
  const int n = db.dofCount();
  File f(withExtension(stem, ".3"), "excitation");
  for (std::size_t k = db.omega.size(); k-- > 0;) {
    for (std::size_t h = 0; h < db.headings.size(); ++h) {
      for (int i = 0; i < n; ++i) {
        const std::complex<double> x =
            db.excitation[k](i, static_cast<int>(h)) / (db.rho * db.g * std::pow(db.ulen, 2 + rotational(db, i)));
        std::fprintf(f.get(), " %13.6E %13.6E %5d %13.6E %13.6E %13.6E %13.6E\n", 2.0 * kPi / db.omega[k],
                     db.headings[h] * 180.0 / kPi, i + 1, std::abs(x), std::arg(x) * 180.0 / kPi, x.real(), x.imag());
      }
    }
  }
  return f.close();
}

fs::path writeStiffness(const HydroDatabase& db, const fs::path& stem) {
  const int n = db.dofCount();
  File f(withExtension(stem, ".hst"), "hydrostatics");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      std::fprintf(f.get(), " %5d %5d %13.6E\n", i + 1, j + 1,
                   db.stiffness(i, j) / (db.rho * db.g * std::pow(db.ulen, 2 + rotational(db, i) + rotational(db, j))));
  return f.close();
}

// the lines of a WAMIT .out that carry the run's constants and the bodies
fs::path writeSummary(const HydroDatabase& db, const fs::path& stem) {
  File f(withExtension(stem, ".out"), "summary (the coefficients are in the .1, .3 and .hst files)");
  std::FILE* o = f.get();
  std::fprintf(o, "\n Gravity: %.17g   Length scale: %.17g\n", db.g, db.ulen);
  if (std::isinf(db.water_depth)) std::fprintf(o, " Water depth: infinite   Water density: %.17g\n", db.rho);
  else std::fprintf(o, " Water depth: %.17g   Water density: %.17g\n", db.water_depth, db.rho);
  for (std::size_t b = 0; b < db.bodies.size(); ++b) {
    const BodyInfo& body = db.bodies[b];
    std::fprintf(o, "\n Body number: N= %zu   Name: %s\n", b + 1, body.name.c_str());
    std::fprintf(o, " XBODY = %.17g YBODY = %.17g ZBODY = %.17g\n", body.p_WR.x(), body.p_WR.y(), body.p_WR.z());
    if (body.has_volume) {
      std::fprintf(o, " Volumes (VOLX,VOLY,VOLZ): %.17g %.17g %.17g\n", body.volume, body.volume, body.volume);
      std::fprintf(o, " Center of Buoyancy (Xb,Yb,Zb): %.17g %.17g %.17g\n", body.p_RB.x(), body.p_RB.y(), body.p_RB.z());
    }
    std::fprintf(o, " Center of Gravity  (Xg,Yg,Zg): %.17g %.17g %.17g\n", body.p_RG.x(), body.p_RG.y(), body.p_RG.z());
  }
  return f.close();
}

}  // namespace

WamitFiles writeWamit(const HydroDatabase& db, const fs::path& stem) {
  const auto problems = db.validate();
  if (!problems.empty()) throw Error(stem.string() + ": cannot write an invalid database: " + problems.front());
  if (!(db.ulen > 0.0 && db.rho > 0.0 && db.g > 0.0)) throw Error(stem.string() + ": ulen, rho and g must be > 0");
  if (!stem.parent_path().empty()) fs::create_directories(stem.parent_path());
  WamitFiles files;
  if (db.hasRadiation() || db.has_a0 || db.has_ainf) files.radiation = writeRadiation(db, stem);
  if (db.has_excitation) files.excitation = writeExcitation(db, stem);
  if (db.has_stiffness) files.hydrostatics = writeStiffness(db, stem);
  files.out = writeSummary(db, stem);
  return files;
}

}  // namespace moonpool::hydro
