// Reading a density file (docs/formats.md, "Mixture JSON" and "Max-entropy density"): a Gaussian
// mixture or a maximum-entropy density, told apart by the document's "method" member ("maxent";
// anything else is read as a mixture). One reader for every caller — Python's wsd.read_density,
// the fuzz target — so every bound and check is the same.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "wsd/density/density.h"

namespace wsd {

// 64 MiB: a mixture of 10^5 components in 3-D is about 20 MB of JSON.
constexpr size_t kMaxDensityFileBytes = size_t{64} << 20;

// The density of the file text `text` (`source` names it in messages): every field validated, a
// maximum-entropy density also checked to integrate to 1 (MaxEntDensity::FromJson); an InputError
// naming `source` and the key otherwise.
std::unique_ptr<Density> DensityFromJson(const std::string& text, const std::string& source);

// The density file `path` (symlinks followed), its size checked with fstat before a byte is read
// (at most kMaxDensityFileBytes), then DensityFromJson.
std::unique_ptr<Density> ReadDensityFile(const std::string& path);

}  // namespace wsd
