#include "tools/hoopsim/plot/figure_files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace hoop::plot {

namespace {

Error failure(const std::string& what, const std::filesystem::path& path, const std::string& why) {
  return Error{"cannot " + what + " " + path.string() + ": " + why};
}

// stdio rather than a stream: errno says why an open, write or close failed.
Result<bool> write_file(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return failure("write", path, std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int write_errno = errno;
  // A full disk may surface only when the buffer is flushed, at close.
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed)
    return failure("write", path, std::strerror(written ? errno : write_errno));
  return true;
}

}  // namespace

Result<std::vector<std::filesystem::path>> write_figures(const std::filesystem::path& dir,
                                                         const std::vector<NamedFigure>& figures,
                                                         Format format) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return failure("create directory", dir, ec.message());
  if (!std::filesystem::is_directory(dir, ec)) {
    return failure("create directory", dir, "it exists and is not a directory");
  }
  std::vector<std::filesystem::path> written;
  for (const NamedFigure& named : figures) {
    const std::filesystem::path path = dir / (named.stem + "." + std::string(format_name(format)));
    const auto bytes = encode(named.figure, format);
    if (!bytes) return failure("write", path, bytes.error().message);
    const auto ok = write_file(path, *bytes);
    if (!ok) return ok.error();
    written.push_back(path);
  }
  return written;
}

}  // namespace hoop::plot
