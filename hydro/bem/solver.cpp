#include "hydro/bem/solver.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numeric>
#include <thread>

#include <Eigen/LU>

#include "engine/error.hpp"
#include "hydro/bem/green_function.hpp"
#include "hydro/bem/rankine.hpp"

namespace moonpool::hydro::bem {

namespace {

using Complex = std::complex<double>;
constexpr Complex kI(0.0, 1.0);

// the free-surface part of the Green function:
//   -4 pi G = 1/R + image_sign / R' + (finite frequency only) k Gw
enum class Limit { zero, infinite, finite };

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// the 6 generalised normals (n, (c - p_ref) x n) of a panel
Vec6 modeNormals(const Panel& p, const Vec3& p_ref) {
  Vec6 n;
  n.head<3>() = p.normal;
  n.tail<3>() = (p.centroid - p_ref).cross(p.normal);
  return n;
}

}  // namespace

std::vector<std::string> SolveSettings::validate() const {
  std::vector<std::string> out;
  if (!(rho > 0.0)) out.push_back("rho: must be > 0");
  if (!(g > 0.0)) out.push_back("g: must be > 0");
  if (threads < 1) out.push_back("threads: must be >= 1");
  if (!std::isinf(depth) || depth < 0.0)
    out.push_back("depth: finite water depth is not implemented in the panel solver; only deep water (depth = infinity)");
  return out;
}

struct Solver::Impl {
  std::vector<BemBody> bodies;
  SolveSettings settings;
  std::vector<Panel> panels;   // all panels of all bodies (the full mesh)
  std::vector<int> body_of;    // body of each panel
  std::vector<Vec6> normals;   // generalised normals of each panel about its body's p_ref
  // symmetry group: element g is a bit mask over the used planes; mirror_[g] the reflection
  std::vector<Vec3> mirror;
  int planes = 0;
  // the fundamental part: full-mesh indices of its panels and, per group element, the full
  // index of each one's mirror image
  std::vector<int> fundamental;
  std::vector<std::vector<int>> image;  // image[g][a]
  mutable std::once_flag green_once;
  mutable std::unique_ptr<WaveGreenFunction> green;

  int groupSize() const { return 1 << planes; }
  // character of group element g in decoupled class p: (-1)^(number of planes in both)
  static double character(int p, int g) { return (std::popcount(static_cast<unsigned>(p & g)) % 2) ? -1.0 : 1.0; }

  const WaveGreenFunction& wave() const {
    std::call_once(green_once, [this] { green = std::make_unique<WaveGreenFunction>(); });
    return *green;
  }

  void setUpSymmetry();
  // S and K of each decoupled class over the fundamental panels `active` (indices into
  // `fundamental`), with -4 pi G = 1/R + s/R' (+ k Gw at finite frequency)
  void assemble(Limit limit, double k, const std::vector<int>& active, std::vector<Eigen::MatrixXcd>& S,
                std::vector<Eigen::MatrixXcd>& K) const;
  // potentials on the full mesh for the normal velocities u (full-mesh rows, one column per
  // right-hand side); rows of panels outside `active`'s images stay zero
  Eigen::MatrixXcd potentials(Limit limit, double k, bool with_lid, const Eigen::MatrixXcd& u,
                              FrequencyResult* timing) const;
  Eigen::MatrixXd addedMassLimit(Limit limit) const;
  Eigen::MatrixXcd radiationNormals() const;
  Eigen::MatrixXd stiffness(bool with_weight) const;
};

void Solver::Impl::setUpSymmetry() {
  const int n = static_cast<int>(panels.size());
  mirror = {Vec3(1, 1, 1)};
  planes = 0;
  fundamental.resize(n);
  std::iota(fundamental.begin(), fundamental.end(), 0);
  image = {fundamental};
  if (!settings.use_symmetry) return;
  PanelMesh all;
  all.panels = panels;
  double scale = 0.0;
  for (const Panel& p : panels) scale = std::max(scale, p.centroid.cwiseAbs().maxCoeff() + p.radius);
  const double tol = 1e-6 * std::max(scale, 1.0);
  const Symmetry sym = detectSymmetry(all, tol);
  std::vector<Vec3> plane_mirrors;
  // a plane is usable when no panel is its own mirror image (centroid on the plane)
  const auto clear = [&](int axis) {
    return std::none_of(panels.begin(), panels.end(), [&](const Panel& p) { return std::abs(p.centroid[axis]) <= tol; });
  };
  if (sym.xz && clear(1)) plane_mirrors.push_back(Vec3(1, -1, 1));
  if (sym.yz && clear(0)) plane_mirrors.push_back(Vec3(-1, 1, 1));
  if (plane_mirrors.empty()) return;
  const int p_count = static_cast<int>(plane_mirrors.size());
  std::vector<Vec3> mirrors(1 << p_count, Vec3(1, 1, 1));
  for (int g = 0; g < (1 << p_count); ++g)
    for (int q = 0; q < p_count; ++q)
      if (g & (1 << q)) mirrors[g] = mirrors[g].cwiseProduct(plane_mirrors[q]);
  // fundamental part: positive side of every used plane
  std::vector<int> fund;
  for (int i = 0; i < n; ++i) {
    bool keep = true;
    for (const Vec3& m : plane_mirrors)
      for (int axis = 0; axis < 2; ++axis)
        if (m[axis] < 0.0 && panels[i].centroid[axis] < 0.0) keep = false;
    if (keep) fund.push_back(i);
  }
  if (static_cast<int>(fund.size()) * (1 << p_count) != n) return;
  // images by centroid look-up in panels sorted by x
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return panels[a].centroid.x() < panels[b].centroid.x(); });
  const auto find = [&](const Vec3& c) {
    auto it = std::lower_bound(order.begin(), order.end(), c.x() - tol,
                               [&](int i, double x) { return panels[i].centroid.x() < x; });
    for (; it != order.end() && panels[*it].centroid.x() <= c.x() + tol; ++it)
      if ((panels[*it].centroid - c).norm() <= tol) return *it;
    return -1;
  };
  std::vector<std::vector<int>> img(1 << p_count, std::vector<int>(fund.size()));
  for (int g = 0; g < (1 << p_count); ++g) {
    for (std::size_t a = 0; a < fund.size(); ++a) {
      const int j = find(panels[fund[a]].centroid.cwiseProduct(mirrors[g]));
      if (j < 0 || panels[j].lid != panels[fund[a]].lid || panels[j].free_surface != panels[fund[a]].free_surface ||
          panels[j].epsilon != panels[fund[a]].epsilon)
        return;
      img[g][a] = j;
    }
  }
  mirror = mirrors;
  planes = p_count;
  fundamental = fund;
  image = img;
}

void Solver::Impl::assemble(Limit limit, double k, const std::vector<int>& active, std::vector<Eigen::MatrixXcd>& S,
                            std::vector<Eigen::MatrixXcd>& K) const {
  const int m = static_cast<int>(active.size());
  const int gs = groupSize();
  const double image_sign = limit == Limit::infinite ? -1.0 : 1.0;
  const bool with_wave = limit == Limit::finite;
  const WaveGreenFunction* gw = with_wave ? &wave() : nullptr;
  S.assign(gs, Eigen::MatrixXcd::Zero(m, m));
  K.assign(gs, Eigen::MatrixXcd::Zero(m, m));
  std::vector<double> chi(gs * gs);
  for (int p = 0; p < gs; ++p)
    for (int g = 0; g < gs; ++g) chi[p * gs + g] = character(p, g);
  const double c4pi = -1.0 / (4.0 * M_PI);
  // column by column (source panel and its mirror images), rows contiguous; with several
  // threads each owns whole columns, so every entry is computed by the same arithmetic
  const auto column = [&](int b) {
    for (int g = 0; g < gs; ++g) {
      const Panel& src = panels[image[g][active[b]]];
      // the source panel's image in z = 0 is handled by mirroring the field point instead
      for (int a = 0; a < m; ++a) {
        const Panel& fld = panels[fundamental[active[a]]];
        const Vec3& x = fld.centroid;
        const bool self = a == b && g == 0;
        const RankineIntegral direct = rankine(src, x, self);
        const Vec3 x_img(x.x(), x.y(), -x.z());
        const RankineIntegral reflected = rankine(src, x_img, false);
        // grad_x of a function of x' = (x, y, -z) flips the z-component
        const Vec3 grad_reflected(reflected.gradient.x(), reflected.gradient.y(), -reflected.gradient.z());
        Complex value = direct.value + image_sign * reflected.value;
        Eigen::Vector3cd grad = (direct.gradient + image_sign * grad_reflected).cast<Complex>();
        if (with_wave) {
          // one-point wave term: Gw at the source centroid, with r = k rho_h, z = k (x3 + xi3).
          // Its z-derivative dGw/dz = Gw + 2/sqrt(r^2 + z^2) holds a 1/R' singularity; that
          // part, 2 k int 1/R' dS, is taken from the exact reflected Rankine integral, which
          // keeps lid panels just below z = 0 accurate (their own image is 2 epsilon away)
          const Vec3 d = x - src.centroid;
          const double rho_h = std::hypot(d.x(), d.y());
          const WaveTerm w = (*gw)(k * rho_h, k * (x.z() + src.centroid.z()));
          value += k * w.value * src.area;
          if (rho_h > 0.0) {
            const Complex radial = k * k * w.d_dr * src.area / rho_h;
            grad.x() += radial * d.x();
            grad.y() += radial * d.y();
          }
          grad.z() += k * k * w.value * src.area + 2.0 * k * reflected.value;
        }
        const Complex s_val = c4pi * value;
        const Complex k_val = c4pi * (fld.normal.x() * grad.x() + fld.normal.y() * grad.y() + fld.normal.z() * grad.z());
        for (int p = 0; p < gs; ++p) {
          S[p](a, b) += chi[p * gs + g] * s_val;
          K[p](a, b) += chi[p * gs + g] * k_val;
        }
      }
    }
  };
  const int threads = std::max(1, std::min(settings.threads, m));
  if (threads == 1) {
    for (int b = 0; b < m; ++b) column(b);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (int b = t; b < m; b += threads) column(b);
      });
    for (std::thread& th : pool) th.join();
  }
  // the jump of the normal derivative of a source layer on the side the normal points to
  for (int p = 0; p < gs; ++p) K[p].diagonal().array() += 0.5;
}

Eigen::MatrixXcd Solver::Impl::potentials(Limit limit, double k, bool with_lid, const Eigen::MatrixXcd& u,
                                          FrequencyResult* timing) const {
  std::vector<int> active;
  for (int a = 0; a < static_cast<int>(fundamental.size()); ++a)
    if (with_lid || !panels[fundamental[a]].lid) active.push_back(a);
  const int m = static_cast<int>(active.size());
  const int gs = groupSize();
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::MatrixXcd> S, K;
  assemble(limit, k, active, S, K);
  // damping lid rows: d phi/dn + k (1 + i epsilon) phi = u (n = -z), i.e. K + k (1 + i eps) S
  if (limit == Limit::finite)
    for (int a = 0; a < m; ++a)
      if (const Panel& f = panels[fundamental[active[a]]]; f.free_surface)
        for (int p = 0; p < gs; ++p) K[p].row(a) += k * Complex(1.0, f.epsilon) * S[p].row(a);
  if (timing) timing->assembly_seconds = seconds(t0);
  Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(u.rows(), u.cols());
  for (int p = 0; p < gs; ++p) {
    // the class-p part of the right-hand sides on the fundamental panels
    Eigen::MatrixXcd up(m, u.cols());
    for (int a = 0; a < m; ++a) {
      up.row(a).setZero();
      for (int g = 0; g < gs; ++g) up.row(a) += character(p, g) * u.row(image[g][active[a]]);
      up.row(a) /= static_cast<double>(gs);
    }
    t0 = std::chrono::steady_clock::now();
    Eigen::MatrixXcd phi_p;
    if (limit == Limit::finite) {
      Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXcd>> lu(K[p]);
      if (timing) timing->lu_seconds += seconds(t0);
      phi_p = S[p] * lu.solve(up);
    } else {
      // k = 0 or infinity: real Green function, a real LU at a quarter of the cost
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K[p].real());
      if (timing) timing->lu_seconds += seconds(t0);
      phi_p = (S[p].real() * lu.solve(Eigen::MatrixXd(up.real()))).cast<Complex>();
    }
    // back to the full mesh: phi(g a) = sum_p chi_p(g) phi_p(a)
    for (int a = 0; a < m; ++a)
      for (int g = 0; g < gs; ++g) phi.row(image[g][active[a]]) += character(p, g) * phi_p.row(a);
  }
  return phi;
}

Eigen::MatrixXcd Solver::Impl::radiationNormals() const {
  const int n = static_cast<int>(panels.size());
  Eigen::MatrixXcd u = Eigen::MatrixXcd::Zero(n, 6 * static_cast<int>(bodies.size()));
  for (int j = 0; j < n; ++j) {
    if (panels[j].lid) continue;
    for (int l = 0; l < 6; ++l) u(j, 6 * body_of[j] + l) = normals[j][l];
  }
  return u;
}

Eigen::MatrixXd Solver::Impl::addedMassLimit(Limit limit) const {
  const Eigen::MatrixXcd u = radiationNormals();
  // no irregular frequencies at k = 0 or infinity: the lid is left out
  const Eigen::MatrixXcd psi = potentials(limit, 0.0, false, u, nullptr);
  const int nd = static_cast<int>(u.cols());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nd, nd);
  for (int j = 0; j < static_cast<int>(panels.size()); ++j) {
    if (panels[j].lid) continue;
    for (int l = 0; l < 6; ++l)
      A.row(6 * body_of[j] + l) -= settings.rho * panels[j].area * normals[j][l] * psi.row(j).real();
  }
  return A;
}

Eigen::MatrixXd Solver::Impl::stiffness(bool with_weight) const {
  const int nb = static_cast<int>(bodies.size());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(6 * nb, 6 * nb);
  const double rg = settings.rho * settings.g;
  for (int b = 0; b < nb; ++b) {
    const BemBody& body = bodies[b];
    const PanelHydrostatics h = panelHydrostatics(body.mesh);
    const Vec3& c = body.p_ref;
    const double V = h.volume;
    const double m = body.mass > 0.0 ? body.mass : settings.rho * V;
    const double mg = with_weight ? m * settings.g : 0.0;
    const Vec3& B = h.p_B;
    const Vec3& G = body.p_cog;
    // waterplane integrals about the reference point
    const double Aw = h.waterplane_area;
    const double Ix = h.waterplane_x - c.x() * Aw, Iy = h.waterplane_y - c.y() * Aw;
    const double Ixx = h.waterplane_xx - 2.0 * c.x() * h.waterplane_x + c.x() * c.x() * Aw;
    const double Iyy = h.waterplane_yy - 2.0 * c.y() * h.waterplane_y + c.y() * c.y() * Aw;
    const double Ixy = h.waterplane_xy - c.x() * h.waterplane_y - c.y() * h.waterplane_x + c.x() * c.y() * Aw;
    Mat6 K = Mat6::Zero();
    K(2, 2) = rg * Aw;
    K(2, 3) = K(3, 2) = rg * Iy;
    K(2, 4) = K(4, 2) = -rg * Ix;
    K(3, 4) = K(4, 3) = -rg * Ixy;
    K(3, 3) = rg * (Iyy + V * (B.z() - c.z())) - mg * (G.z() - c.z());
    K(4, 4) = rg * (Ixx + V * (B.z() - c.z())) - mg * (G.z() - c.z());
    K(3, 5) = -rg * V * (B.x() - c.x()) + mg * (G.x() - c.x());
    K(4, 5) = -rg * V * (B.y() - c.y()) + mg * (G.y() - c.y());
    C.block<6, 6>(6 * b, 6 * b) = K;
  }
  return C;
}

Solver::Solver(std::vector<BemBody> bodies, const SolveSettings& settings) : impl_(std::make_unique<Impl>()) {
  const std::vector<std::string> problems = settings.validate();
  if (!problems.empty()) {
    std::string msg = "panel solver settings:";
    for (const std::string& p : problems) msg += "\n  " + p;
    throw Error(msg);
  }
  if (bodies.empty()) throw Error("panel solver: no bodies");
  impl_->settings = settings;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BemBody& body = bodies[b];
    if (body.mesh.hullCount() == 0)
      throw Error("panel solver: body " + std::to_string(b) + " (" + body.mesh.name + ") has no hull panels");
    for (const Panel& p : body.mesh.panels) {
      impl_->panels.push_back(p);
      impl_->body_of.push_back(static_cast<int>(b));
      impl_->normals.push_back(modeNormals(p, body.p_ref));
    }
  }
  impl_->bodies = std::move(bodies);
  impl_->setUpSymmetry();
}

Solver::~Solver() = default;

FrequencyResult Solver::solve(double omega, const std::vector<double>& headings) const {
  const Impl& s = *impl_;
  if (!(omega > 0.0) || !std::isfinite(omega)) throw Error("panel solver: omega must be finite and > 0");
  const auto t_start = std::chrono::steady_clock::now();
  const double k = omega * omega / s.settings.g;
  const int n = static_cast<int>(s.panels.size());
  const int nd = 6 * static_cast<int>(s.bodies.size());
  const int nh = static_cast<int>(headings.size());
  // right-hand sides: radiation normals, then minus the incident normal velocity per heading.
  // Incident potential (exp(-i omega t)): Phi_I = -(i g / omega) e^(k z) e^(i k (x cos b + y sin b))
  Eigen::MatrixXcd u(n, nd + nh);
  u.leftCols(nd) = s.radiationNormals();
  Eigen::MatrixXcd phi_i = Eigen::MatrixXcd::Zero(n, nh), dphi_i = Eigen::MatrixXcd::Zero(n, nh);
  for (int j = 0; j < n; ++j) {
    const Panel& p = s.panels[j];
    for (int h = 0; h < nh; ++h) {
      const double cb = std::cos(headings[h]), sb = std::sin(headings[h]);
      const Complex phase = std::exp(Complex(k * p.centroid.z(), k * (p.centroid.x() * cb + p.centroid.y() * sb)));
      const Complex phi = -kI * s.settings.g / omega * phase;
      // grad Phi_I = Phi_I (i k cos b, i k sin b, k)
      const Complex dn = phi * (kI * k * cb * p.normal.x() + kI * k * sb * p.normal.y() + k * p.normal.z());
      if (!p.lid) {
        phi_i(j, h) = phi;
        dphi_i(j, h) = dn;
      }
      // on a damping lid the incident wave leaves -i epsilon k Phi_I of the condition to the
      // diffracted one (Phi_I itself satisfies d phi/dz = k phi)
      u(j, nd + h) = p.free_surface ? -kI * p.epsilon * k * phi : p.lid ? Complex(0.0) : -dn;
    }
  }
  FrequencyResult r;
  r.omega = omega;
  const Eigen::MatrixXcd pot = s.potentials(Limit::finite, k, true, u, &r);
  r.added_mass = Eigen::MatrixXd::Zero(nd, nd);
  r.damping = Eigen::MatrixXd::Zero(nd, nd);
  Eigen::MatrixXcd exc = Eigen::MatrixXcd::Zero(nd, nh), fk = exc, hask = exc;
  const double rho = s.settings.rho;
  for (int j = 0; j < n; ++j) {
    const Panel& p = s.panels[j];
    if (p.lid) continue;
    const int row = 6 * s.body_of[j];
    for (int l = 0; l < 6; ++l) {
      const double na = s.normals[j][l] * p.area;
      // A = -rho Re int psi n, B = -rho omega Im int psi n (exp(-i omega t), n into the fluid)
      r.added_mass.row(row + l) -= rho * na * pot.row(j).head(nd).real();
      r.damping.row(row + l) -= rho * omega * na * pot.row(j).head(nd).imag();
      // F = -i omega rho int (Phi_I + Phi_D) n
      fk.row(row + l) += -kI * omega * rho * na * phi_i.row(j);
      exc.row(row + l) += -kI * omega * rho * na * (phi_i.row(j) + pot.row(j).tail(nh));
      hask.row(row + l) += -kI * omega * rho * na * phi_i.row(j);
    }
    // Haskind: F_m = -i omega rho int (Phi_I dpsi_m/dn - psi_m dPhi_I/dn) over all hulls
    for (int mode = 0; mode < nd; ++mode)
      hask.row(mode) -= -kI * omega * rho * p.area * pot(j, mode) * dphi_i.row(j);
  }
  // to WAMIT's exp(+i omega t): the complex amplitude of a real signal is conjugated
  r.excitation = exc.conjugate();
  r.froude_krylov = fk.conjugate();
  r.haskind = hask.conjugate();
  r.solve_seconds = seconds(t_start) - r.assembly_seconds - r.lu_seconds;
  return r;
}

Eigen::MatrixXd Solver::addedMassZero() const { return impl_->addedMassLimit(Limit::zero); }
Eigen::MatrixXd Solver::addedMassInfinite() const { return impl_->addedMassLimit(Limit::infinite); }
Eigen::MatrixXd Solver::hydrostaticStiffness() const { return impl_->stiffness(true); }
Eigen::MatrixXd Solver::buoyancyStiffness() const { return impl_->stiffness(false); }
const std::vector<BemBody>& Solver::bodies() const { return impl_->bodies; }
const SolveSettings& Solver::settings() const { return impl_->settings; }

SystemInfo Solver::systemInfo() const {
  SystemInfo info;
  info.panels = static_cast<int>(impl_->panels.size());
  info.lid_panels = static_cast<int>(std::count_if(impl_->panels.begin(), impl_->panels.end(), [](const Panel& p) { return p.lid; }));
  info.symmetry_planes = impl_->planes;
  info.unknowns = static_cast<int>(impl_->fundamental.size());
  info.systems = impl_->groupSize();
  return info;
}

HydroDatabase makeDatabase(const Solver& solver, const std::vector<FrequencyResult>& results,
                           const std::vector<double>& headings) {
  HydroDatabase db;
  db.source = "bem";
  db.rho = solver.settings().rho;
  db.g = solver.settings().g;
  db.ulen = 1.0;
  db.water_depth = std::numeric_limits<double>::infinity();
  const std::vector<BemBody>& bodies = solver.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    BodyInfo info;
    info.name = bodies[b].mesh.name;
    info.dof_offset = 6 * static_cast<int>(b);
    info.dof_count = 6;
    info.p_WR = bodies[b].p_ref;
    const PanelHydrostatics h = panelHydrostatics(bodies[b].mesh);
    info.volume = h.volume;
    info.p_RB = h.p_B - bodies[b].p_ref;
    info.p_RG = bodies[b].p_cog - bodies[b].p_ref;
    info.has_volume = true;
    db.bodies.push_back(info);
  }
  std::vector<int> order(results.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return results[a].omega < results[b].omega; });
  // headings ascending, the excitation columns with them
  std::vector<int> by_heading(headings.size());
  std::iota(by_heading.begin(), by_heading.end(), 0);
  std::sort(by_heading.begin(), by_heading.end(), [&](int a, int b) { return headings[a] < headings[b]; });
  for (int h : by_heading) db.headings.push_back(headings[h]);
  db.has_excitation = !headings.empty();
  for (int i : order) {
    db.omega.push_back(results[i].omega);
    db.added_mass.push_back(results[i].added_mass);
    db.damping.push_back(results[i].damping);
    if (!db.has_excitation) continue;
    Eigen::MatrixXcd x(results[i].excitation.rows(), static_cast<Eigen::Index>(headings.size()));
    for (std::size_t c = 0; c < by_heading.size(); ++c) x.col(static_cast<Eigen::Index>(c)) = results[i].excitation.col(by_heading[c]);
    db.excitation.push_back(x);
  }
  db.a0 = solver.addedMassZero();
  db.has_a0 = true;
  db.ainf = solver.addedMassInfinite();
  db.has_ainf = true;
  db.stiffness = solver.buoyancyStiffness();
  db.has_stiffness = true;
  return db;
}

}  // namespace moonpool::hydro::bem
