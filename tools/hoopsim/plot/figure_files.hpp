#pragma once
// Writing figures to disk: the one part of the plotting that touches the file system, kept
// apart so that everything else stays pure (figures in, bytes out).

#include <filesystem>
#include <string>
#include <vector>

#include "core/util/result.hpp"
#include "tools/hoopsim/plot/figure.hpp"

namespace hoop::plot {

struct NamedFigure {
  std::string stem;  // the file's name inside the directory, without the extension
  Figure figure;
};

// Creates `dir` (and its parents) when missing and writes each figure there as
// stem.png or stem.svg. Returns the paths written, or an error naming the path that failed
// and why.
Result<std::vector<std::filesystem::path>> write_figures(const std::filesystem::path& dir,
                                                         const std::vector<NamedFigure>& figures,
                                                         Format format);

}  // namespace hoop::plot
