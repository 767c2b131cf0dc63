// hoopsim serve's truth log (truth_log.hpp).

#include "tools/hoopsim/serve/truth_log.hpp"

#include <cerrno>
#include <cstring>

namespace hoop::tools {

Result<std::unique_ptr<TruthLog>> TruthLog::open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return Error{"--truth " + path + ": " + std::strerror(errno)};
  std::fputs("t,x,y,z,vx,vy,vz,ground,thrust,locked\n", f);
  std::fflush(f);
  return std::unique_ptr<TruthLog>(new TruthLog(f));
}

TruthLog::~TruthLog() {
  std::fclose(file_);
}

void TruthLog::record(const TruthSample& s) {
  if (s.t + 1e-9 < next_t_ || !s.plant) return;
  next_t_ = s.t + kPeriodS;
  const auto& p = s.plant->position();
  const auto& v = s.plant->velocity();
  std::fprintf(file_, "%.3f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%d,%u,%d\n", s.t, p.x(), p.y(), p.z(),
               v.x(), v.y(), v.z(), s.plant->on_ground() ? 1 : 0, s.thrust, s.locked ? 1 : 0);
  std::fflush(file_);
}

}  // namespace hoop::tools
