// libFuzzer target: a metocean record through the record readers and the resampling a weather
// analysis does next. The first byte says which reader: even, the NDBC reader (historical or
// realtime, told apart by the file itself); odd, the CSV reader.
#include "engine/error.hpp"
#include "study/metocean_record.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool csv = data[0] % 2 == 1;
  const auto file = moonpool::fuzz::writeFile(csv ? "record.csv" : "record.txt",
                                              {reinterpret_cast<const char*>(data) + 1, size - 1});
  try {
    const auto record = moonpool::study::readMetoceanRecord(file);
    moonpool::study::resampleToWaveCadence(record);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
