// A value quoted in a message is cut once, by OneLine (core/errors.h), so its count of the bytes
// left out is the value's: a 1000-character config_hash of a meta.json is shown as its first 32
// bytes and "(970 more bytes)" of its 1002-byte JSON text (the readers used to cut it to 40 first
// and then report 8 more bytes); a maxent density file's value likewise.
#include <gtest/gtest.h>

#include <string>

#include "wsd/core/errors.h"
#include "wsd/density/maxent_density.h"
#include "wsd/harness/results_folder.h"

namespace wsd {
namespace {

std::string MessageOf(void (*read)(const std::string&), const std::string& text) {
  try {
    read(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(QuotedValues, CountTheBytesLeftOutOfTheWholeValue) {
  const std::string hash(1000, 'x');
  const std::string meta = MessageOf([](const std::string& text) { ParseMetaJson(text, "meta.json", "DIR"); },
                                     "{\"config_hash\": \"" + hash + "\", \"runs_total\": 1}");
  EXPECT_NE(meta.find("(" + std::to_string(1002 - kMaxFileValueShown) + " more bytes)"), std::string::npos) << meta;
  const std::string method(500, 'm');
  const std::string density = MessageOf([](const std::string& text) { MaxEntDensity::FromJson(text, "d.json"); },
                                        "{\"method\": \"" + method + "\"}");
  EXPECT_NE(density.find("(" + std::to_string(502 - kMaxFileValueShown) + " more bytes)"), std::string::npos)
      << density;
}

}  // namespace
}  // namespace wsd
