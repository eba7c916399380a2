#include "study/metocean_record.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "engine/error.hpp"
#include "scenes/scene_tree.hpp"

namespace moonpool::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> readLines(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> splitWhitespace(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool parseNumber(const std::string& s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

[[noreturn]] void failAt(const std::filesystem::path& file, int line, const std::string& message) {
  throw Error(file.string() + ":" + std::to_string(line) + ": " + message);
}

// times must run one way only: oldest first (ascending) or, for realtime files, newest first
void checkOrder(const std::filesystem::path& file, const std::vector<MetoceanSample>& s, bool descending) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    const bool ok = descending ? s[i].t < s[i - 1].t : s[i].t > s[i - 1].t;
    if (ok) continue;
    const std::string how = s[i].t == s[i - 1].t ? "a time repeats" : "times go back and forth";
    failAt(file, s[i].line,
           "time " + formatTime(s[i].t) + " after " + formatTime(s[i - 1].t) + " at line " + std::to_string(s[i - 1].line) +
               ": " + how + " (they must run " + (descending ? "newest first throughout)" : "oldest first throughout)"));
  }
}

void finishRecord(MetoceanRecord& r) {
  r.has_direction = std::any_of(r.samples.begin(), r.samples.end(),
                                [](const MetoceanSample& s) { return std::isfinite(s.wave_dir_from); });
  std::size_t without = 0;
  for (const MetoceanSample& s : r.samples) without += s.hasWaves() ? 0 : 1;
  r.notes.push_back(r.format + " " + r.file.filename().string() + ": " + std::to_string(r.samples.size()) +
                    " rows, " + std::to_string(without) + " without Hs or Tp (missing)" +
                    (r.has_direction ? "" : ", no wave direction"));
}

// ISO 8601 UTC: YYYY-MM-DD[T ]hh:mm[:ss][Z]
bool parseIsoTime(const std::string& s, UnixTime& t) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, sec = 0;
  char sep = 0;
  int used = 0;
  if (std::sscanf(s.c_str(), "%4d-%2d-%2d%c%2d:%2d%n", &y, &mo, &d, &sep, &h, &mi, &used) != 6) return false;
  if (sep != 'T' && sep != ' ') return false;
  std::string rest = s.substr(static_cast<std::size_t>(used));
  if (!rest.empty() && rest[0] == ':') {
    int n = 0;
    if (std::sscanf(rest.c_str(), ":%2d%n", &sec, &n) != 1) return false;
    rest = rest.substr(static_cast<std::size_t>(n));
  }
  if (rest == "Z") rest.clear();
  if (!rest.empty() || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || sec > 59) return false;
  t = unixTime(y, mo, d, h, mi, sec);
  return true;
}

}  // namespace

bool MetoceanSample::hasWaves() const { return std::isfinite(hs) && std::isfinite(tp); }

UnixTime unixTime(int year, int month, int day, int hour, int minute, int second) {
  // days from civil (proleptic Gregorian), after H. Hinnant's algorithm
  const int y = year - (month <= 2 ? 1 : 0);
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const std::int64_t days = static_cast<std::int64_t>(era) * 146097 + doe - 719468;
  return days * 86400 + hour * 3600 + minute * 60 + second;
}

namespace {
void civil(UnixTime t, int& y, int& mo, int& d, int& h, int& mi) {
  std::int64_t days = t / 86400, secs = t % 86400;
  if (secs < 0) {
    secs += 86400;
    days -= 1;
  }
  const std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  mo = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (mo <= 2 ? 1 : 0));
  h = static_cast<int>(secs / 3600);
  mi = static_cast<int>(secs % 3600 / 60);
}
}  // namespace

std::string formatTime(UnixTime t) {
  int y, mo, d, h, mi;
  civil(t, y, mo, d, h, mi);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d %02d:%02d", y, mo, d, h, mi);
  return buf;
}

std::string formatMonth(UnixTime t) { return formatTime(t).substr(0, 7); }

MetoceanRecord readNdbc(const std::filesystem::path& file) {
  const std::vector<std::string> lines = readLines(file);
  MetoceanRecord rec;
  rec.file = file;
  std::vector<std::string> columns;
  bool units_line = false;
  std::map<std::string, std::size_t> col;
  const auto find = [&](std::initializer_list<const char*> names) -> long {
    for (const char* n : names) {
      const auto it = col.find(n);
      if (it != col.end()) return static_cast<long>(it->second);
    }
    return -1;
  };
  long c_year = -1, c_month = -1, c_day = -1, c_hour = -1, c_minute = -1, c_hs = -1, c_tp = -1, c_dir = -1,
       c_wspd = -1, c_wdir = -1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    const std::string& line = lines[i];
    if (trim(line).empty()) continue;
    const bool header = line[0] == '#' || std::isalpha(static_cast<unsigned char>(trim(line)[0]));
    if (header) {
      std::string text = trim(line);
      if (text[0] == '#') text = text.substr(1);
      if (columns.empty()) {
        columns = splitWhitespace(text);
        for (std::size_t c = 0; c < columns.size(); ++c) col[columns[c]] = c;
        c_year = find({"YY", "YYYY"});
        c_month = find({"MM"});
        c_day = find({"DD"});
        c_hour = find({"hh"});
        c_minute = find({"mm"});
        c_hs = find({"WVHT"});
        c_tp = find({"DPD"});
        c_dir = find({"MWD"});
        c_wspd = find({"WSPD", "SPD"});
        c_wdir = find({"WDIR", "WD"});
        if (c_year < 0 || c_month < 0 || c_day < 0 || c_hour < 0)
          failAt(file, line_no, "expected an NDBC header with the time columns YY MM DD hh [mm]");
        if (c_hs < 0) failAt(file, line_no, "no WVHT column (significant wave height): a record needs Hs");
        if (c_tp < 0) failAt(file, line_no, "no DPD column (dominant wave period): a record needs Tp");
      } else {
        units_line = true;  // realtime and newer historical files: a second header line of units
      }
      continue;
    }
    if (columns.empty()) failAt(file, line_no, "data before the NDBC header line (YY MM DD hh mm WDIR ...)");
    const std::vector<std::string> f = splitWhitespace(line);
    if (f.size() != columns.size())
      failAt(file, line_no,
             "expected " + std::to_string(columns.size()) + " fields as the header, got " + std::to_string(f.size()));
    // a field: MM (realtime) or the column's 9s (historical) are missing
    const auto value = [&](long c, double nines) {
      if (c < 0) return kNaN;
      const std::string& s = f[static_cast<std::size_t>(c)];
      if (s == "MM") return kNaN;
      double v = 0.0;
      if (!parseNumber(s, v)) failAt(file, line_no, columns[static_cast<std::size_t>(c)] + ": expected a number or MM, got '" + s + "'");
      return v == nines ? kNaN : v;
    };
    const auto whole = [&](long c, const char* what) {
      const double v = c < 0 ? 0.0 : value(c, kNaN);
      // (within an int's range, so that the cast below is defined)
      if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 1e6)
        failAt(file, line_no, std::string(what) + ": expected a whole number");
      return static_cast<int>(v);
    };
    int year = whole(c_year, "YY");
    if (year < 100) year += 1900;  // two-digit years of the files before 1999
    const int month = whole(c_month, "MM"), day = whole(c_day, "DD"), hour = whole(c_hour, "hh");
    const int minute = whole(c_minute, "mm");
    if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || hour < 0 || minute < 0)
      failAt(file, line_no, "not a valid date and time");
    MetoceanSample s;
    s.t = unixTime(year, month, day, hour, minute, 0);
    s.hs = value(c_hs, 99.0);
    s.tp = value(c_tp, 99.0);
    s.wave_dir_from = value(c_dir, 999.0);
    s.wind_speed = value(c_wspd, 99.0);
    s.wind_dir_from = value(c_wdir, 999.0);
    s.line = line_no;
    rec.samples.push_back(s);
  }
  if (columns.empty()) throw Error(file.string() + ": empty file (no NDBC header line)");
  if (rec.samples.empty()) throw Error(file.string() + ": no data rows");
  // realtime files are newest first; the order of the first two times decides, all others follow
  const bool descending = rec.samples.size() > 1 && rec.samples[1].t < rec.samples[0].t;
  checkOrder(file, rec.samples, descending);
  if (descending) std::reverse(rec.samples.begin(), rec.samples.end());
  rec.format = descending ? "NDBC realtime" : "NDBC historical";
  finishRecord(rec);
  if (descending) rec.notes.push_back("rows were newest first: read in reverse");
  if (units_line && !descending) rec.notes.push_back("a units header line was skipped");
  return rec;
}

MetoceanRecord readMetoceanCsv(const std::filesystem::path& file) {
  const std::vector<std::string> lines = readLines(file);
  MetoceanRecord rec;
  rec.file = file;
  rec.format = "CSV";
  const std::vector<std::string> known = {"time", "hs", "tp", "wave_dir_from", "wind_speed", "wind_dir_from"};
  std::vector<int> role;  // per file column: index into known
  int header_line = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    const std::string text = trim(lines[i]);
    if (text.empty() || text[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(lines[i]);
    for (std::string field; std::getline(ss, field, ',');) f.push_back(trim(field));
    if (!lines[i].empty() && lines[i].back() == ',') f.push_back("");
    if (!header_line) {
      header_line = line_no;
      for (const std::string& name : f) {
        const auto it = std::find(known.begin(), known.end(), name);
        if (it == known.end()) {
          const std::string near = scene::closestMatch(name, known);
          failAt(file, line_no, "unknown column '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                    "; columns: time, hs, tp[, wave_dir_from, wind_speed, wind_dir_from]");
        }
        const int r = static_cast<int>(it - known.begin());
        if (std::find(role.begin(), role.end(), r) != role.end()) failAt(file, line_no, "column '" + name + "' twice");
        role.push_back(r);
      }
      for (int r = 0; r < 3; ++r) {
        if (std::find(role.begin(), role.end(), r) == role.end())
          failAt(file, line_no, "no '" + known[static_cast<std::size_t>(r)] + "' column: a record needs time, hs and tp");
      }
      continue;
    }
    if (f.size() != role.size())
      failAt(file, line_no, "expected " + std::to_string(role.size()) + " fields as the header, got " + std::to_string(f.size()));
    MetoceanSample s{0, kNaN, kNaN, kNaN, kNaN, kNaN, line_no};
    for (std::size_t c = 0; c < f.size(); ++c) {
      const std::string& v = f[c];
      if (role[c] == 0) {
        if (!parseIsoTime(v, s.t)) failAt(file, line_no, "time: expected YYYY-MM-DDThh:mm[:ss][Z] (UTC), got '" + v + "'");
        continue;
      }
      double x = kNaN;
      if (!v.empty() && v != "nan" && v != "NaN" && !parseNumber(v, x))
        failAt(file, line_no, known[static_cast<std::size_t>(role[c])] + ": expected a number or nothing, got '" + v + "'");
      double* target[] = {nullptr, &s.hs, &s.tp, &s.wave_dir_from, &s.wind_speed, &s.wind_dir_from};
      *target[role[c]] = x;
    }
    if ((std::isfinite(s.hs) && s.hs < 0.0) || (std::isfinite(s.tp) && s.tp <= 0.0))
      failAt(file, line_no, "hs must be >= 0 and tp > 0");
    rec.samples.push_back(s);
  }
  if (!header_line) throw Error(file.string() + ": empty file (no header line time, hs, tp)");
  if (rec.samples.empty()) throw Error(file.string() + ": no data rows");
  checkOrder(file, rec.samples, false);
  finishRecord(rec);
  return rec;
}

MetoceanRecord readMetoceanRecord(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".csv" ? readMetoceanCsv(file) : readNdbc(file);
}

UnixTime waveCadence(const MetoceanRecord& record) {
  std::map<UnixTime, std::size_t> count;
  const MetoceanSample* prev = nullptr;
  for (const MetoceanSample& s : record.samples) {
    if (!s.hasWaves()) continue;
    if (prev) ++count[s.t - prev->t];
    prev = &s;
  }
  if (count.empty()) throw Error(record.file.string() + ": fewer than two records with both Hs and Tp");
  // the most common interval; the shorter one on a tie
  return std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; })
      ->first;
}

// the most slots a resampled record may have with most of them missing (about 19 years at 10 min)
constexpr std::size_t kMaxSlots = 1000000;

MetoceanRecord resampleToWaveCadence(const MetoceanRecord& record) {
  const UnixTime dt = waveCadence(record);
  const auto first = std::find_if(record.samples.begin(), record.samples.end(),
                                  [](const MetoceanSample& s) { return s.hasWaves(); });
  const auto last = std::find_if(record.samples.rbegin(), record.samples.rend(),
                                 [](const MetoceanSample& s) { return s.hasWaves(); });
  const UnixTime t0 = first->t;
  const std::size_t n = static_cast<std::size_t>((last->t - t0 + dt / 2) / dt) + 1;
  // a time far off (a mistyped year) would make millions of empty slots: name the largest gap
  if (n > kMaxSlots && n > 20 * record.samples.size()) {
    std::size_t at = 1;
    for (std::size_t i = 1; i < record.samples.size(); ++i)
      if (record.samples[i].t - record.samples[i - 1].t > record.samples[at].t - record.samples[at - 1].t) at = i;
    const MetoceanSample &a = record.samples[at - 1], &b = record.samples[at];
    throw Error(record.file.string() + ": the record's " + std::to_string(record.samples.size()) + " rows span " +
                std::to_string(n) + " slots of " + std::to_string(dt / 60) + " min, nearly all missing; the largest gap is " +
                "from " + formatTime(a.t) + " (line " + std::to_string(a.line) + ") to " + formatTime(b.t) + " (line " +
                std::to_string(b.line) + "): is a time wrong?");
  }
  MetoceanRecord out;
  out.file = record.file;
  out.format = record.format;
  out.has_direction = record.has_direction;
  out.notes = record.notes;
  out.samples.resize(n, MetoceanSample{0, kNaN, kNaN, kNaN, kNaN, kNaN, 0});
  std::vector<UnixTime> wave_off(n, dt), wind_off(n, dt);  // distance of the chosen sample to the slot
  std::vector<bool> any_row(n, false);
  std::size_t off_grid = 0, dropped = 0, outside = 0;
  for (const MetoceanSample& s : record.samples) {
    const double k_real = std::floor(static_cast<double>(s.t - t0) / static_cast<double>(dt) + 0.5);
    if (k_real < 0 || k_real >= static_cast<double>(n)) {
      ++outside;
      continue;
    }
    const std::size_t k = static_cast<std::size_t>(k_real);
    MetoceanSample& slot = out.samples[k];
    slot.t = t0 + static_cast<UnixTime>(k) * dt;
    const UnixTime off = std::abs(s.t - slot.t);
    any_row[k] = true;
    if (!slot.line) slot.line = s.line;
    if (s.hasWaves()) {
      if (off != 0) ++off_grid;
      if (wave_off[k] < dt) ++dropped;
      if (off < wave_off[k]) {
        wave_off[k] = off;
        slot.hs = s.hs;
        slot.tp = s.tp;
        slot.wave_dir_from = s.wave_dir_from;
        slot.line = s.line;
      }
    }
    if (std::isfinite(s.wind_speed) && off < wind_off[k]) {
      wind_off[k] = off;
      slot.wind_speed = s.wind_speed;
      slot.wind_dir_from = s.wind_dir_from;
    }
  }
  std::size_t no_row = 0, no_waves = 0;
  for (std::size_t k = 0; k < n; ++k) {
    out.samples[k].t = t0 + static_cast<UnixTime>(k) * dt;
    if (!any_row[k]) ++no_row;
    else if (!out.samples[k].hasWaves()) ++no_waves;
  }
  std::string note = "resampled to the wave cadence of " + std::to_string(dt / 60) + " min: " +
                     std::to_string(record.samples.size()) + " rows -> " + std::to_string(n) + " records from " +
                     formatTime(t0) + " to " + formatTime(out.samples.back().t) + "; " +
                     std::to_string(no_row + no_waves) + " records missing (" + std::to_string(no_row) +
                     " with no row near, " + std::to_string(no_waves) + " whose rows lack Hs or Tp)";
  if (off_grid) note += "; " + std::to_string(off_grid) + " wave rows off the grid taken at the nearest record time";
  if (dropped) note += "; " + std::to_string(dropped) + " wave rows dropped for a nearer one in the same record";
  if (outside) note += "; " + std::to_string(outside) + " rows outside the wave records' span left out";
  out.notes.push_back(note);
  return out;
}

}  // namespace moonpool::study
