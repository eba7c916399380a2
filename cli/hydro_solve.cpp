#include "cli/hydro_solve.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "engine/error.hpp"
#include "hydro/bem/hull_generators.hpp"
#include "hydro/bem/mesh_formats.hpp"
#include "hydro/bem/solve_cache.hpp"
#include "hydro/wamit_writer.hpp"

namespace moonpool::cli {

namespace {

namespace fs = std::filesystem;
namespace bem = hydro::bem;
constexpr double kPi = std::numbers::pi;

// set by SIGINT/SIGTERM during a solve; the solve stops after the frequency being solved
std::atomic<bool> g_solve_stop{false};
extern "C" void onSolveSignal(int) { g_solve_stop.store(true); }

double parseNumber(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) throw Error(what + ": '" + s + "' is not a number");
  return v;
}

Vec3 point(const std::vector<double>& v, const char* what) {
  if (v.empty()) return Vec3::Zero();
  if (v.size() != 3) throw Error(std::string(what) + ": expected three numbers x,y,z [m]");
  return {v[0], v[1], v[2]};
}

std::string duration(double s) {
  char buf[64];
  if (s < 90.0) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400.0) std::snprintf(buf, sizeof buf, "%.0f min %02.0f s", std::floor(s / 60.0), std::fmod(s, 60.0));
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600.0);
  return buf;
}

// progress of a solve on stderr: a live line on a terminal, a plain line every 10 s otherwise
class SolveProgress {
 public:
  SolveProgress() : tty_(isatty(STDERR_FILENO) != 0) {}
  void update(const bem::CacheProgress& p) {
    if (p.omega == 0.0) {
      if (p.cached > 0) std::fprintf(stderr, "%d of %d frequencies found in the cache\n", p.cached, p.total);
      return;
    }
    const bool last = p.done == p.total;
    if (!tty_ && !last && p.elapsed - last_ < 10.0) return;
    last_ = p.elapsed;
    char buf[200];
    std::snprintf(buf, sizeof buf, "frequency %d / %d (omega %.3f rad/s), %s elapsed, %s to go", p.done, p.total,
                  p.omega, duration(p.elapsed).c_str(), duration(p.remaining).c_str());
    if (tty_) std::fprintf(stderr, "\r%s\033[K", buf);
    else std::fprintf(stderr, "%s\n", buf);
    shown_ = true;
    std::fflush(stderr);
  }
  void finish() {
    if (tty_ && shown_) std::fprintf(stderr, "\n");
  }

 private:
  bool tty_;
  double last_ = 0.0;
  bool shown_ = false;
};

void writeStl(const fs::path& path, const TriMesh& mesh, const std::string& name) {
  std::FILE* f = std::fopen(path.string().c_str(), "w");
  if (!f) throw Error(path.string() + ": cannot write");
  std::fprintf(f, "solid %s\n", name.c_str());
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    std::fprintf(f, "facet normal %.9g %.9g %.9g\nouter loop\n", n.x(), n.y(), n.z());
    for (const Vec3* v : {&a, &b, &c}) std::fprintf(f, "vertex %.17g %.17g %.17g\n", v->x(), v->y(), v->z());
    std::fprintf(f, "endloop\nendfacet\n");
  }
  std::fprintf(f, "endsolid %s\n", name.c_str());
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw Error(path.string() + ": write failed");
}

void set(double& field, double value) {
  if (!std::isnan(value)) field = value;
}

}  // namespace

std::vector<double> parseValues(const std::string& spec, const std::string& what) {
  std::vector<std::string> parts;
  const char sep = spec.find(':') != std::string::npos ? ':' : ',';
  std::stringstream ss(spec);
  for (std::string part; std::getline(ss, part, sep);) parts.push_back(part);
  if (sep == ':') {
    if (parts.size() != 3) throw Error(what + ": expected min:max:count, got '" + spec + "'");
    const double lo = parseNumber(parts[0], what), hi = parseNumber(parts[1], what);
    const double count = parseNumber(parts[2], what);
    if (!(count >= 2.0 && count == std::floor(count) && hi > lo))
      throw Error(what + ": in min:max:count, count must be a whole number >= 2 and max > min");
    const int n = static_cast<int>(count);
    std::vector<double> out;
    for (int i = 0; i < n; ++i) out.push_back(i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1));
    return out;
  }
  std::vector<double> out;
  for (const auto& p : parts) out.push_back(parseNumber(p, what));
  if (out.empty()) throw Error(what + ": no values given");
  return out;
}

HydroSolveCommands addHydroSolveCommands(CLI::App& hydro, HydroSolveRequest& s, HydroGenerateRequest& g) {
  HydroSolveCommands c;
  c.solve = hydro.add_subcommand("solve", "compute a hydrodynamic database with the built-in panel method (cached)");
  c.solve->add_option("mesh", s.meshes, "hull mesh(es), one body each: .gdf, .dat, or STL/OBJ/... (clipped at z = 0)")
      ->required();
  c.solve->add_option("--omega", s.omega, "frequencies [rad/s]: a,b,c or min:max:count")->capture_default_str();
  c.solve->add_option("--headings-deg", s.headings_deg, "wave headings [deg]: a,b,c or min:max:count")->capture_default_str();
  c.solve->add_option("--symmetry", s.symmetry, "auto: use the symmetry planes found; none")
      ->check(CLI::IsMember({"auto", "none"}))
      ->capture_default_str();
  c.solve->add_flag("--lid,!--no-lid", s.lid, "waterplane lid against irregular frequencies (default on)");
  c.solve->add_option("--lid-size", s.lid_size, "lid panel size [m] (default: the hull's mean panel size)");
  c.solve->add_option("--gap-lid", s.gap_lid,
                      "damping lid on the free surface of the rectangle xmin,xmax,ymin,ymax [m] (the gap between hulls)")
      ->delimiter(',')
      ->expected(4);
  c.solve->add_option("--gap-epsilon", s.gap_epsilon, "damping coefficient epsilon of the gap lid [-]")->capture_default_str();
  c.solve->add_option("--scale", s.scale, "metres per mesh file unit (STL/OBJ/...)")->capture_default_str();
  c.solve->add_option("--ref", s.ref, "reference point x y z of the bodies [m] (default 0 0 0)")->expected(3)->delimiter(',');
  c.solve->add_option("--cog", s.cog, "centre of gravity x y z [m] (default: the reference point)")->expected(3)->delimiter(',');
  c.solve->add_option("--out", s.out, "folder for NAME.1 .3 .hst .out")->capture_default_str();
  c.solve->add_option("--name", s.name, "NAME of the output files (default: the first mesh's stem)");
  c.solve->add_option("--cache", s.cache, "cache folder (default $MOONPOOL_CACHE/bem or ~/.cache/moonpool/bem)");
  c.solve->add_option("--rho", s.rho, "water density [kg/m^3]")->capture_default_str();
  c.solve->add_option("--g", s.g, "gravity [m/s^2]")->capture_default_str();

  c.generate = hydro.add_subcommand("generate", "write a parametric hull (BEM frame: origin on the waterline, x forward, z up; metres)");
  c.generate->add_option("kind", g.kind, "sphere, ellipsoid, box, ship, catamaran or spar")
      ->required()
      ->check(CLI::IsMember({"sphere", "ellipsoid", "box", "ship", "catamaran", "spar"}));
  c.generate->add_option("--out", g.out, "FILE.gdf or FILE.dat (immersed panels) or FILE.stl (closed hull)")->required();
  c.generate->add_option("--panel-size", g.panel_size, "target panel size [m]");
  c.generate->add_option("--radius", g.radius, "sphere radius [m]");
  c.generate->add_option("--centre-z", g.centre_z, "sphere or ellipsoid centre height [m]");
  c.generate->add_option("--semi-axes", g.semi_axes, "ellipsoid semi-axes a,b,c [m]")->expected(3)->delimiter(',');
  c.generate->add_option("--length", g.length, "box, ship or demihull length [m]");
  c.generate->add_option("--beam", g.beam, "box, ship or demihull beam [m]");
  c.generate->add_option("--draft", g.draft, "draft [m]");
  c.generate->add_option("--depth", g.depth, "keel to deck [m]");
  c.generate->add_option("--cb", g.cb, "block coefficient of the ship or demihull");
  c.generate->add_option("--spacing", g.spacing, "catamaran: between the demihull centrelines [m]");
  c.generate->add_option("--deck-thickness", g.deck_thickness, "catamaran deck box thickness [m]");
  c.generate->add_option("--diameter", g.diameter, "spar diameter below water [m]");
  c.generate->add_option("--freeboard", g.freeboard, "spar height above water [m]");
  c.generate->add_option("--top-diameter", g.top_diameter, "spar diameter at the top (taper) [m]");
  c.generate->add_option("--plate-diameter", g.plate_diameter, "spar heave plate diameter [m] (0: none)");
  c.generate->add_option("--plate-thickness", g.plate_thickness, "spar heave plate thickness [m]");
  return c;
}

int hydroSolve(const HydroSolveRequest& req) {
  std::vector<double> omegas = parseValues(req.omega, "--omega");
  std::vector<double> headings;
  for (double h : parseValues(req.headings_deg, "--headings-deg")) headings.push_back(h * kPi / 180.0);
  if (!(req.scale > 0.0)) throw Error("--scale: must be > 0");
  const Vec3 p_ref = point(req.ref, "--ref");
  const Vec3 p_cog = req.cog.empty() ? p_ref : point(req.cog, "--cog");

  bem::SolveSettings settings;
  settings.rho = req.rho;
  settings.g = req.g;
  settings.use_symmetry = req.symmetry == "auto";
  std::vector<bem::BemBody> bodies;
  for (const fs::path& file : req.meshes) {
    bem::BemBody body;
    body.mesh = bem::readPanelMesh(file, req.scale);
    const bem::MeshReport report = bem::checkMesh(body.mesh, 0.0, req.g);
    for (const auto& w : report.warnings) std::fprintf(stderr, "warning: %s: %s\n", file.c_str(), w.c_str());
    if (!report.errors.empty()) {
      std::string msg = file.string() + ":";
      for (const auto& e : report.errors) msg += " " + e + ";";
      msg.pop_back();
      throw Error(msg);
    }
    const int hull = body.mesh.hullCount();
    if (req.lid) bem::addLid(body.mesh, req.lid_size > 0.0 ? req.lid_size : bem::meanPanelSize(body.mesh));
    std::fprintf(stderr, "%s: %d hull panels, %d lid panels, volume %.6g m^3, largest panel radius %.3g m\n",
                 body.mesh.name.c_str(), hull, body.mesh.lidCount(), report.volume, report.max_panel_radius);
    body.p_ref = p_ref;
    body.p_cog = p_cog;
    bodies.push_back(std::move(body));
  }
  if (!req.gap_lid.empty()) {
    // the damping lid rides with the first body (lid panels carry no pressure force)
    const double size = req.lid_size > 0.0 ? req.lid_size : bem::meanPanelSize(bodies.front().mesh);
    bem::addDampingLid(bodies.front().mesh, Eigen::Vector2d(req.gap_lid[0], req.gap_lid[2]),
                       Eigen::Vector2d(req.gap_lid[1], req.gap_lid[3]), size, req.gap_epsilon);
    std::fprintf(stderr, "damping lid: x %g..%g m, y %g..%g m, epsilon %g\n", req.gap_lid[0], req.gap_lid[1],
                 req.gap_lid[2], req.gap_lid[3], req.gap_epsilon);
  }
  std::string skipped;
  omegas = bem::resolvedFrequencies(omegas, bodies, req.g, &skipped);
  if (!skipped.empty()) std::fprintf(stderr, "warning: --omega: %s\n", skipped.c_str());
  const fs::path cache = req.cache.empty() ? bem::defaultCacheDir() : req.cache;

  g_solve_stop.store(false);
  std::signal(SIGINT, onSolveSignal);
  std::signal(SIGTERM, onSolveSignal);
  SolveProgress progress;
  bem::CachedSolve result;
  try {
    result = bem::solveCached(bodies, settings, omegas, headings, cache,
                              [&](const bem::CacheProgress& p) { progress.update(p); }, &g_solve_stop);
  } catch (...) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    throw;
  }
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!result.complete) {
    std::fprintf(stderr, "interrupted: the finished frequencies are kept in %s; the same command resumes\n",
                 result.folder.c_str());
    return 130;
  }
  const std::string name = req.name.empty() ? req.meshes.front().stem().string() : req.name;
  const hydro::WamitFiles files = hydro::writeWamit(result.database, req.out / name);
  std::printf("solved %d of %zu frequencies (the rest from the cache %s)\n", result.solved, omegas.size(),
              result.folder.c_str());
  for (const fs::path* f : {&files.radiation, &files.excitation, &files.hydrostatics, &files.out})
    if (!f->empty()) std::printf("wrote %s\n", f->c_str());
  return 0;
}

int hydroGenerate(const HydroGenerateRequest& r) {
  bem::Hull hull;
  const std::string name = r.out.stem().string();
  if (r.kind == "sphere") {
    bem::SphereDef d;
    set(d.radius, r.radius);
    set(d.centre_z, r.centre_z);
    set(d.panel_size, r.panel_size);
    hull = bem::makeSphereHull(d, name);
  } else if (r.kind == "ellipsoid") {
    bem::EllipsoidDef d;
    if (!r.semi_axes.empty()) d.semi_axes = point(r.semi_axes, "--semi-axes");
    set(d.centre_z, r.centre_z);
    set(d.panel_size, r.panel_size);
    hull = bem::makeEllipsoidHull(d, name);
  } else if (r.kind == "box") {
    bem::BoxBargeDef d;
    set(d.length, r.length);
    set(d.beam, r.beam);
    set(d.draft, r.draft);
    set(d.depth, r.depth);
    set(d.panel_size, r.panel_size);
    hull = bem::makeBoxBargeHull(d, name);
  } else if (r.kind == "ship" || r.kind == "catamaran") {
    bem::CatamaranDef cat;
    bem::MonohullDef d = r.kind == "ship" ? bem::MonohullDef{} : cat.demihull;
    set(d.length, r.length);
    set(d.beam, r.beam);
    set(d.draft, r.draft);
    set(d.depth, r.depth);
    set(d.block_coefficient, r.cb);
    set(d.panel_size, r.panel_size);
    if (r.kind == "ship") {
      hull = bem::makeMonohullHull(d, name);
    } else {
      cat.demihull = d;
      set(cat.spacing, r.spacing);
      set(cat.deck_thickness, r.deck_thickness);
      hull = bem::makeCatamaranHull(cat, name);
    }
  } else if (r.kind == "spar") {
    bem::SparDef d;
    set(d.diameter, r.diameter);
    set(d.draft, r.draft);
    set(d.freeboard, r.freeboard);
    set(d.top_diameter, r.top_diameter);
    set(d.plate_diameter, r.plate_diameter);
    set(d.plate_thickness, r.plate_thickness);
    set(d.panel_size, r.panel_size);
    hull = bem::makeSparHull(d, name);
  } else {
    throw Error("generate: unknown kind '" + r.kind + "' (sphere, ellipsoid, box, ship, catamaran, spar)");
  }
  std::string ext = r.out.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (!r.out.parent_path().empty()) fs::create_directories(r.out.parent_path());
  if (ext == ".gdf") {
    bem::GdfHeader h;
    h.symmetry = bem::detectSymmetry(hull.immersed);
    bem::writeGdf(r.out, hull.immersed, h);
  } else if (ext == ".dat") {
    bem::writeNemohDat(r.out, hull.immersed, bem::detectSymmetry(hull.immersed).xz);
  } else if (ext == ".stl") {
    writeStl(r.out, hull.surface, name);
  } else {
    throw Error(r.out.string() + ": the extension must be .gdf, .dat or .stl");
  }
  const MeshVolume v = meshVolume(hull.surface);
  double wet = 0.0;
  for (const bem::Panel& p : hull.immersed.panels) wet += p.centroid.z() * p.normal.z() * p.area;
  std::printf("wrote %s: %zu immersed panels, displaced volume %.6g m^3 (closed hull %zu triangles, %.6g m^3)\n",
              r.out.c_str(), hull.immersed.panels.size(), wet, hull.surface.triangles.size(), v.volume);
  return 0;
}

}  // namespace moonpool::cli
