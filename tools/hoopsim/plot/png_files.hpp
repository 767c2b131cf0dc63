#pragma once
// Writing figures to disk: the one part of the plotting that touches the file system, kept
// apart so that everything else stays pure (images in, bytes out).

#include <filesystem>
#include <string>
#include <vector>

#include "core/util/result.hpp"
#include "tools/hoopsim/plot/image.hpp"

namespace hoop::plot {

struct NamedImage {
  std::string file;  // a file name inside the directory
  Image image;
};

// Creates `dir` (and its parents) when missing and writes each image there as PNG. Returns
// the paths written, or an error naming the path that failed and why.
Result<std::vector<std::filesystem::path>> write_pngs(const std::filesystem::path& dir,
                                                      const std::vector<NamedImage>& images);

}  // namespace hoop::plot
