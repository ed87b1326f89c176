// One libFuzzer target per reader of fuzz_oracle.h, chosen at build time by WSD_FUZZ_READER
// (fuzz/CMakeLists.txt): it applies the oracle to each input and aborts on a defect, so libFuzzer
// keeps the input as a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_oracle.h"

namespace {

std::string CheckInput(const std::string& text) {
#if WSD_FUZZ_READER == 1
  return wsd::fuzz::CheckRobotFile(text);
#elif WSD_FUZZ_READER == 2
  return wsd::fuzz::CheckExperimentConfig(text, WSD_SOURCE_DIR "/experiments");
#elif WSD_FUZZ_READER == 3
  return wsd::fuzz::CheckScene(text);
#elif WSD_FUZZ_READER == 4
  return wsd::fuzz::CheckMixtureJson(text);
#elif WSD_FUZZ_READER == 5
  return wsd::fuzz::CheckUrdf(text);
#elif WSD_FUZZ_READER == 6
  return wsd::fuzz::CheckMetaJson(text);
#elif WSD_FUZZ_READER == 7
  return wsd::fuzz::CheckDensityFile(text);
#else
#error \
    "WSD_FUZZ_READER must be 1 (robot file), 2 (experiment config), 3 (scene), 4 (mixture JSON), 5 (URDF), 6 (meta.json) or 7 (density file)"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string defect = CheckInput(std::string(reinterpret_cast<const char*>(data), size));
  if (!defect.empty()) {
    std::fprintf(stderr, "wsd fuzz oracle: %.4096s\n", defect.c_str());
    std::abort();
  }
  return 0;
}
