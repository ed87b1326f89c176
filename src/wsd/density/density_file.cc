#include "wsd/density/density_file.h"

#include <nlohmann/json.hpp>

#include "wsd/core/files.h"
#include "wsd/density/maxent_density.h"
#include "wsd/gmm/gaussian_mixture.h"

namespace wsd {

std::unique_ptr<Density> DensityFromJson(const std::string& text, const std::string& source) {
  // A document that is not JSON, or not an object, is the mixture reader's to name.
  const nlohmann::json root = nlohmann::json::parse(text, nullptr, false);
  if (root.is_object() && root.contains("method") && root["method"] == "maxent")
    return std::make_unique<MaxEntDensity>(MaxEntDensity::FromJson(text, source));
  return std::make_unique<MixtureDensity>(GaussianMixture::FromJson(text, source));
}

std::unique_ptr<Density> ReadDensityFile(const std::string& path) {
  return DensityFromJson(ReadFileAtMost(path, kMaxDensityFileBytes, "is a folder, not a density file",
                                        "cannot open the density file", "a density file may hold at most 64 MiB"),
                         path);
}

}  // namespace wsd
