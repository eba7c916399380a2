#include "hydro/capytaine_reader.hpp"

#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "hydro/netcdf_header.hpp"

namespace moonpool::hydro {

namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// read-only NetCDF file; every error names the file
class NcFile {
 public:
  explicit NcFile(const fs::path& path) : name_(path.string()) {
    checkClassicHeader(path);  // before libnetcdf sizes its tables from the header's counts
    const int status = nc_open(name_.c_str(), NC_NOWRITE, &id_);
    if (status != NC_NOERR) throw HydroFileError(name_ + ": expected a NetCDF file (" + nc_strerror(status) + ")");
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  [[noreturn]] void fail(const std::string& what) const { throw HydroFileError(name_ + ": " + what); }
  void check(int status, const std::string& what) const {
    if (status != NC_NOERR) fail(what + " (" + nc_strerror(status) + ")");
  }

  std::optional<int> var(const std::string& name) const {
    int v = 0;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) return std::nullopt;
    return v;
  }
  int requireVar(const std::string& name, const std::string& why) const {
    const auto v = var(name);
    if (!v) fail("expected the variable '" + name + "'" + why);
    return *v;
  }
  std::optional<std::size_t> dimLength(const std::string& name) const {
    int d = 0;
    std::size_t len = 0;
    if (nc_inq_dimid(id_, name.c_str(), &d) != NC_NOERR) return std::nullopt;
    check(nc_inq_dimlen(id_, d, &len), "dimension '" + name + "': cannot read its length");
    return len;
  }

  struct Shape {
    nc_type type = NC_NAT;
    std::vector<std::string> dims;
    std::vector<std::size_t> lens;
    std::size_t size() const {
      std::size_t n = 1;
      for (std::size_t l : lens) n *= l;
      return n;
    }
  };
  Shape shape(int v, const std::string& name) const {
    Shape s;
    int ndims = 0;
    check(nc_inq_var(id_, v, nullptr, &s.type, &ndims, nullptr, nullptr), "variable '" + name + "': cannot read it");
    std::vector<int> ids(static_cast<std::size_t>(ndims));
    check(nc_inq_vardimid(id_, v, ids.data()), "variable '" + name + "': cannot read its dimensions");
    for (int d : ids) {
      char dim_name[NC_MAX_NAME + 1] = {};
      std::size_t len = 0;
      check(nc_inq_dim(id_, d, dim_name, &len), "variable '" + name + "': cannot read its dimensions");
      s.dims.emplace_back(dim_name);
      s.lens.push_back(len);
    }
    // a few bytes of header can declare a variable of billions of values: a database holds far
    // fewer (1000 frequencies x 100 headings x 60 dofs is 6e6), so more is refused, not allocated
    constexpr std::size_t kMaxValues = 100'000'000;
    std::size_t n = 1;
    for (std::size_t l : s.lens)
      if (l != 0 && n > kMaxValues / l) fail("variable '" + name + "': more than 1e8 values, far more than a database holds");
      else n *= l;
    return s;
  }

  std::vector<double> doubles(int v, const std::string& name) const {
    std::vector<double> out(shape(v, name).size());
    check(nc_get_var_double(id_, v, out.data()), "variable '" + name + "': expected numbers");
    return out;
  }

  // NC_STRING values, or NC_CHAR rows whose last dimension is the character count
  std::vector<std::string> strings(int v, const std::string& name) const {
    const Shape s = shape(v, name);
    std::vector<std::string> out;
    if (s.type == NC_STRING) {
      std::vector<char*> p(s.size(), nullptr);
      check(nc_get_var_string(id_, v, p.data()), "variable '" + name + "': cannot read its strings");
      for (const char* c : p) out.emplace_back(c ? c : "");
      nc_free_string(p.size(), p.data());
    } else if (s.type == NC_CHAR) {
      const std::size_t len = s.lens.empty() ? 1 : s.lens.back();
      std::vector<char> c(s.size());
      check(nc_get_var_text(id_, v, c.data()), "variable '" + name + "': cannot read its characters");
      for (std::size_t r = 0; len > 0 && r < c.size() / len; ++r) {
        std::string row(c.data() + r * len, len);
        row = row.substr(0, row.find('\0'));
        while (!row.empty() && row.back() == ' ') row.pop_back();
        out.push_back(row);
      }
    } else {
      fail("variable '" + name + "': expected strings (NC_STRING or NC_CHAR)");
    }
    return out;
  }

  // a numeric global attribute of one value
  std::optional<double> attribute(const std::string& name) const {
    nc_type t = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(id_, NC_GLOBAL, name.c_str(), &t, &len) != NC_NOERR) return std::nullopt;
    if (len != 1 || t == NC_CHAR || t == NC_STRING) fail("global attribute '" + name + "': expected one number");
    double v = 0.0;
    check(nc_get_att_double(id_, NC_GLOBAL, name.c_str(), &v), "global attribute '" + name + "': expected a number");
    return v;
  }

  const std::string& name() const { return name_; }

 private:
  std::string name_;
  int id_ = -1;
};

// a numeric variable addressed through the named dimensions it must have; every other
// dimension (body_name, g, rho, water_depth, forward_speed, ...) must have length 1
struct Array {
  std::vector<double> values;
  std::vector<std::size_t> strides;  // of the requested dimensions, in request order
  double at(std::initializer_list<std::size_t> index) const {
    std::size_t flat = 0, k = 0;
    for (std::size_t i : index) flat += i * strides[k++];
    return values[flat];
  }
};

Array readArray(const NcFile& f, const std::string& name, const std::vector<std::string>& wanted) {
  const int v = f.requireVar(name, "");
  const NcFile::Shape s = f.shape(v, name);
  // row-major strides of the stored dimensions
  std::vector<std::size_t> stride(s.dims.size());
  std::size_t step = 1;
  for (std::size_t d = s.dims.size(); d-- > 0;) {
    stride[d] = step;
    step *= s.lens[d];
  }
  Array a;
  std::vector<bool> used(s.dims.size(), false);
  for (const std::string& w : wanted) {
    const auto it = std::find(s.dims.begin(), s.dims.end(), w);
    if (it == s.dims.end())
      f.fail("variable '" + name + "': expected dimensions (" + join(wanted) + "), has (" + join(s.dims) + ")");
    const auto d = static_cast<std::size_t>(it - s.dims.begin());
    a.strides.push_back(stride[d]);
    used[d] = true;
  }
  for (std::size_t d = 0; d < s.dims.size(); ++d) {
    if (!used[d] && s.lens[d] != 1) {
      f.fail("variable '" + name + "': dimension '" + s.dims[d] + "' has length " + std::to_string(s.lens[d]) +
             ", expected 1 (only (" + join(wanted) + ") may vary)");
    }
  }
  a.values = f.doubles(v, name);
  return a;
}

// scalar coordinate (variable of one value), else global attribute, else the default
double scalar(const NcFile& f, const std::string& name, double fallback) {
  if (const auto v = f.var(name)) {
    const std::vector<double> values = f.doubles(*v, name);
    if (values.size() != 1) {
      f.fail("variable '" + name + "': expected a single value, got " + std::to_string(values.size()) +
             " (runs over several values are not supported)");
    }
    return values.front();
  }
  return f.attribute(name).value_or(fallback);
}

// a coordinate variable whose length must be the length of its dimension
std::size_t coordinateLength(const NcFile& f, const std::string& dim, std::size_t got) {
  const auto len = f.dimLength(dim);
  if (!len) f.fail("expected the dimension '" + dim + "'");
  if (got != *len) {
    f.fail("variable '" + dim + "': " + std::to_string(got) + " values, expected the " + std::to_string(*len) +
           " of dimension '" + dim + "'");
  }
  return *len;
}

// omega [rad/s] of each entry of the frequency dimension
std::vector<double> readOmega(const NcFile& f, const std::string& freq_dim, double g, double depth) {
  const std::string source = f.var("omega") ? "omega" : freq_dim;
  const std::vector<double> v = f.doubles(f.requireVar(source, " (frequency coordinate)"), source);
  coordinateLength(f, freq_dim, v.size());
  std::vector<double> w(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!(v[k] >= 0.0)) f.fail("variable '" + source + "': expected values >= 0, got " + std::to_string(v[k]));
    if (source == "omega") {
      w[k] = v[k];
    } else if (source == "period") {
      w[k] = 2.0 * std::numbers::pi / v[k];  // T = inf is omega 0, T = 0 is omega inf
    } else {
      // dispersion relation omega^2 = g k tanh(k h), from k or from the wavelength 2 pi / k
      const double kw = source == "wavenumber" ? v[k] : 2.0 * std::numbers::pi / v[k];
      w[k] = std::sqrt(g * kw * (std::isfinite(depth) ? std::tanh(kw * depth) : 1.0));
    }
  }
  return w;
}

struct DofLayout {
  std::vector<BodyInfo> bodies;
  std::map<std::string, int> index;  // dof name in the file -> database dof
};

// bodies from the "body__dof" prefixes, rigid dofs first in the fixed order, then the others
DofLayout layoutDofs(const NcFile& f, const std::vector<std::string>& names, const std::vector<std::string>& body_order) {
  static const char* const rigid[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // prefix, full names
  for (const std::string& n : names) {
    const auto cut = n.rfind("__");
    const std::string prefix = cut == std::string::npos ? "" : n.substr(0, cut);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& gr) { return gr.first == prefix; });
    if (it == groups.end()) {
      groups.push_back({prefix, {}});
      it = groups.end() - 1;
    }
    it->second.push_back(n);
  }
  // the order of body_name ("a+b") when it names every prefix
  auto rank = [&](const std::string& prefix) {
    for (std::size_t b = 0; b < body_order.size(); ++b)
      if (lower(body_order[b]) == lower(prefix)) return static_cast<int>(b);
    return -1;
  };
  if (std::all_of(groups.begin(), groups.end(), [&](const auto& gr) { return rank(gr.first) >= 0; }))
    std::stable_sort(groups.begin(), groups.end(), [&](const auto& x, const auto& y) { return rank(x.first) < rank(y.first); });

  DofLayout layout;
  int offset = 0;
  for (const auto& [prefix, dofs] : groups) {
    std::vector<std::string> slots(6);
    std::vector<std::string> generalized;
    for (const std::string& n : dofs) {
      const std::string mode = lower(prefix.empty() ? n : n.substr(prefix.size() + 2));
      const auto r = std::find(std::begin(rigid), std::end(rigid), mode);
      if (layout.index.count(n)) f.fail("variable 'influenced_dof': dof '" + n + "' appears twice");
      layout.index[n] = -1;
      if (r == std::end(rigid)) {
        generalized.push_back(n);
      } else {
        slots[static_cast<std::size_t>(r - std::begin(rigid))] = n;
      }
    }
    BodyInfo body;
    body.name = !prefix.empty() ? prefix : body_order.size() == 1 ? body_order.front() : fs::path(f.name()).stem().string();
    for (int q = 0; q < 6; ++q) {
      if (slots[q].empty()) {
        f.fail("variable 'influenced_dof': body '" + body.name + "' has no dof '" + rigid[q] +
               "', expected the 6 rigid dofs Surge, Sway, Heave, Roll, Pitch, Yaw for every body");
      }
      layout.index[slots[q]] = offset + q;
    }
    for (std::size_t q = 0; q < generalized.size(); ++q) layout.index[generalized[q]] = offset + 6 + static_cast<int>(q);
    body.dof_offset = offset;
    body.dof_count = 6 + static_cast<int>(generalized.size());
    offset += body.dof_count;
    layout.bodies.push_back(body);
  }
  return layout;
}

// database dof of each entry of a dof coordinate
std::vector<int> mapDofs(const NcFile& f, const std::string& coordinate, const std::vector<std::string>& names,
                         const DofLayout& layout) {
  coordinateLength(f, coordinate, names.size());
  if (names.size() != layout.index.size())
    f.fail("variable '" + coordinate + "': expected the same dofs as 'influenced_dof'");
  std::vector<int> out;
  for (const std::string& n : names) {
    const auto it = layout.index.find(n);
    if (it == layout.index.end()) f.fail("variable '" + coordinate + "': dof '" + n + "' is not in 'influenced_dof'");
    out.push_back(it->second);
  }
  return out;
}

}  // namespace

HydroDatabase readCapytaine(const fs::path& nc_file) {
  const NcFile f(nc_file);
  HydroDatabase db;
  db.source = nc_file.string();
  db.rho = scalar(f, "rho", 1000.0);
  db.g = scalar(f, "g", 9.81);
  db.water_depth = scalar(f, "water_depth", std::numeric_limits<double>::infinity());

  const bool has_radiation = f.var("added_mass").has_value();
  const bool has_split = f.var("diffraction_force") && f.var("Froude_Krylov_force");
  const bool has_total = f.var("excitation_force").has_value();
  if (!has_radiation && !has_split && !has_total)
    f.fail("expected the variable 'added_mass' or 'diffraction_force' and 'Froude_Krylov_force' (no Capytaine result)");
  if (!has_split && !has_total && (f.var("diffraction_force") || f.var("Froude_Krylov_force")))
    f.fail("expected both 'diffraction_force' and 'Froude_Krylov_force' (or 'excitation_force')");
  if (has_radiation) f.requireVar("radiation_damping", " beside 'added_mass'");
  db.has_excitation = has_split || has_total;
  const std::vector<std::string> forces =
      has_split ? std::vector<std::string>{"diffraction_force", "Froude_Krylov_force"} : std::vector<std::string>{"excitation_force"};

  // the frequency dimension of the results
  const std::string probe = has_radiation ? "added_mass" : forces.front();
  const NcFile::Shape probe_shape = f.shape(*f.var(probe), probe);
  std::vector<std::string> freq_dims;
  for (const std::string& d : probe_shape.dims)
    if (d == "omega" || d == "period" || d == "wavenumber" || d == "wavelength") freq_dims.push_back(d);
  if (freq_dims.size() != 1) {
    f.fail("variable '" + probe + "': expected one frequency dimension (omega, period, wavenumber or wavelength), has (" +
           join(probe_shape.dims) + ")");
  }
  const std::string freq_dim = freq_dims.front();
  const std::vector<double> w = readOmega(f, freq_dim, db.g, db.water_depth);

  // ascending omega; omega 0 and infinity are the limits of A
  std::vector<std::size_t> order(w.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w[a] < w[b]; });
  std::optional<std::size_t> k0, kinf;
  std::vector<std::size_t> regular;
  for (std::size_t k : order) {
    if (w[k] == 0.0) {
      k0 = k;
    } else if (std::isinf(w[k])) {
      kinf = k;
    } else {
      if (!regular.empty() && w[regular.back()] == w[k])
        f.fail("variable '" + freq_dim + "': frequency " + std::to_string(w[k]) + " rad/s appears twice");
      regular.push_back(k);
      db.omega.push_back(w[k]);
    }
  }

  // bodies and dofs
  std::vector<std::string> body_order;
  if (const auto v = f.var("body_name")) {
    const std::vector<std::string> names = f.strings(*v, "body_name");
    if (names.size() == 1) {
      for (std::size_t start = 0;;) {
        const auto plus = names.front().find('+', start);
        body_order.push_back(names.front().substr(start, plus - start));
        if (plus == std::string::npos) break;
        start = plus + 1;
      }
    }
  }
  const std::vector<std::string> influenced =
      f.strings(f.requireVar("influenced_dof", " (dof coordinate)"), "influenced_dof");
  const DofLayout layout = layoutDofs(f, influenced, body_order);
  db.bodies = layout.bodies;
  const int n = db.dofCount();
  const std::vector<int> inf_map = mapDofs(f, "influenced_dof", influenced, layout);
  std::vector<int> rad_map;
  if (const auto v = f.var("radiating_dof")) rad_map = mapDofs(f, "radiating_dof", f.strings(*v, "radiating_dof"), layout);
  const std::size_t ni = inf_map.size(), nr = rad_map.size();

  if (has_radiation) {
    if (rad_map.empty()) f.fail("expected the variable 'radiating_dof' (dof coordinate of 'added_mass')");
    const std::vector<std::string> dims = {freq_dim, "radiating_dof", "influenced_dof"};
    const Array a = readArray(f, "added_mass", dims);
    const Array b = readArray(f, "radiation_damping", dims);
    // A(i, j): force in dof i (influenced) from motion of dof j (radiating)
    auto matrix = [&](const Array& m, std::size_t k) {
      Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
      for (std::size_t r = 0; r < nr; ++r)
        for (std::size_t i = 0; i < ni; ++i) out(inf_map[i], rad_map[r]) = m.at({k, r, i});
      return out;
    };
    for (std::size_t k : regular) {
      db.added_mass.push_back(matrix(a, k));
      db.damping.push_back(matrix(b, k));
    }
    if (k0) {
      db.has_a0 = true;
      db.a0 = matrix(a, *k0);
    }
    if (kinf) {
      db.has_ainf = true;
      db.ainf = matrix(a, *kinf);
    }
  }

  if (db.has_excitation) {
    const std::vector<double> dirs = f.doubles(f.requireVar("wave_direction", " (heading coordinate)"), "wave_direction");
    coordinateLength(f, "wave_direction", dirs.size());
    std::vector<std::size_t> by_heading(dirs.size());
    for (std::size_t h = 0; h < dirs.size(); ++h) by_heading[h] = h;
    std::stable_sort(by_heading.begin(), by_heading.end(), [&](std::size_t a, std::size_t b) { return dirs[a] < dirs[b]; });
    for (std::size_t h : by_heading) {
      if (!db.headings.empty() && db.headings.back() == dirs[h])
        f.fail("variable 'wave_direction': direction " + std::to_string(dirs[h]) + " rad appears twice");
      db.headings.push_back(dirs[h]);
    }
    // real and imaginary parts: the 'complex' coordinate when present, else ["re", "im"]
    const auto ncomplex = f.dimLength("complex");
    if (!ncomplex || *ncomplex != 2) f.fail("expected the dimension 'complex' of length 2 (re, im)");
    std::size_t ire = 0, iim = 1;
    if (const auto v = f.var("complex")) {
      const std::vector<std::string> parts = f.strings(*v, "complex");
      if (parts == std::vector<std::string>{"im", "re"}) {
        std::swap(ire, iim);
      } else if (parts != std::vector<std::string>{"re", "im"}) {
        f.fail("variable 'complex': expected the values [\"re\", \"im\"]");
      }
    }
    std::vector<Array> parts;
    for (const std::string& name : forces) parts.push_back(readArray(f, name, {"complex", freq_dim, "wave_direction", "influenced_dof"}));
    for (std::size_t k : regular) {
      Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(n, static_cast<int>(dirs.size()));
      for (std::size_t hs = 0; hs < by_heading.size(); ++hs) {
        for (std::size_t i = 0; i < ni; ++i) {
          std::complex<double> c = 0.0;
          for (const Array& p : parts) c += std::complex<double>(p.at({ire, k, by_heading[hs], i}), p.at({iim, k, by_heading[hs], i}));
          if (!std::isfinite(c.real()) || !std::isfinite(c.imag())) {
            f.fail("variable '" + join(forces) + "': not finite at omega " + std::to_string(w[k]) + " rad/s, dof '" +
                   influenced[i] + "'");
          }
          // exp(-i omega t) to exp(+i omega t): the same real force has the conjugate amplitude
          x(inf_map[i], static_cast<int>(hs)) = std::conj(c);
        }
      }
      db.excitation.push_back(x);
    }
  }

  if (f.var("hydrostatic_stiffness")) {
    if (rad_map.empty()) f.fail("expected the variable 'radiating_dof' (dof coordinate of 'hydrostatic_stiffness')");
    const Array c = readArray(f, "hydrostatic_stiffness", {"influenced_dof", "radiating_dof"});
    db.stiffness = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t i = 0; i < ni; ++i)
      for (std::size_t r = 0; r < nr; ++r) db.stiffness(inf_map[i], rad_map[r]) = c.at({i, r});
    db.has_stiffness = true;
  }

  const std::vector<std::string> problems = db.validate();
  // validate() prefixes the source, which fail() adds again
  if (!problems.empty()) f.fail("inconsistent data: " + problems.front().substr(db.source.size() + 2));
  return db;
}

}  // namespace moonpool::hydro
