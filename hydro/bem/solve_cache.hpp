#pragma once
// A disk cache of panel-method solves, so that a hull is solved once and reused, and a long solve
// resumes after an interruption without losing finished frequencies.
//
// The key is the SHA-256 of everything the result depends on: every panel's vertices and lid
// flag, the bodies' names, reference points, centres of gravity and masses, the settings, the
// frequencies and headings in the order given, and the cache format version. Its folder
// cache_dir/KEY/ holds
//   frequency_NNN.txt   one per finished frequency (NNN its index in the list given), exact
//   database.txt        the finished database (with A(0), A(inf), hydrostatics), exact
//   hydro.1 .3 .hst .out   the same as a WAMIT set, for other tools
// Every file is written to a temporary name and renamed into place, so a file that exists is
// complete. The text files hold doubles as hexadecimal floats: a round trip is bit-exact.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hydro/bem/solver.hpp"
#include "hydro/database.hpp"
#include "hydro/wamit_reader.hpp"

namespace moonpool::hydro::bem {

struct CacheProgress {
  int done = 0;            // frequencies finished, those found in the cache included
  int total = 0;           // frequencies asked for
  int cached = 0;          // found in the cache at the start
  double omega = 0.0;      // the frequency just finished [rad/s]
  double elapsed = 0.0;    // wall time of this call so far [s]
  double remaining = 0.0;  // expected wall time to go, from the mean of this call's solves [s]
};
// called once at the start (omega 0, done = cached) and after every frequency solved
using CacheProgressFn = std::function<void(const CacheProgress&)>;

struct CachedSolve {
  HydroDatabase database;        // valid when complete
  std::filesystem::path folder;  // the cache folder of this solve
  WamitFiles wamit;              // the WAMIT set in it, when complete
  int solved = 0;                // frequencies solved by this call (not found in the cache)
  bool complete = false;         // false when stopped before the end
};

// the cache key (64 hex digits)
std::string solveKey(const std::vector<BemBody>& bodies, const SolveSettings& settings,
                     const std::vector<double>& omegas, const std::vector<double>& headings);

// the database of the bodies at the frequencies omegas [rad/s] (positive, distinct) and wave
// headings [rad], from the cache where it holds them, else solved and cached. When *stop becomes
// true the call returns after the frequency being solved is written (complete = false). Throws
// Error on invalid input (and what the Solver throws) or when the cache cannot be written.
// the user's solve cache: $MOONPOOL_CACHE/bem, else $XDG_CACHE_HOME/moonpool/bem, else
// $HOME/.cache/moonpool/bem, else .moonpool-cache/bem
std::filesystem::path defaultCacheDir();

CachedSolve solveCached(const std::vector<BemBody>& bodies, const SolveSettings& settings,
                        const std::vector<double>& omegas, const std::vector<double>& headings,
                        const std::filesystem::path& cache_dir, const CacheProgressFn& progress = {},
                        const std::atomic<bool>* stop = nullptr);

// the file layer. Writers are atomic (temporary file, then rename) and throw Error; readers give
// nothing for a missing, truncated or malformed file (the cache then solves again).
void writeFrequencyFile(const std::filesystem::path& path, const FrequencyResult& result);
std::optional<FrequencyResult> readFrequencyFile(const std::filesystem::path& path);
void writeDatabaseFile(const std::filesystem::path& path, const HydroDatabase& db);
std::optional<HydroDatabase> readDatabaseFile(const std::filesystem::path& path);

// the frequencies [rad/s] every body's panels resolve (bem::resolvedOmega, the coarsest body
// decides); *skipped says what was left out (empty when nothing). Throws Error when none is left.
std::vector<double> resolvedFrequencies(const std::vector<double>& omegas, const std::vector<BemBody>& bodies, double g,
                                        std::string* skipped = nullptr);

}  // namespace moonpool::hydro::bem
