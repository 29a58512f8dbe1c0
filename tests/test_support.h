// Small helpers shared by the tests.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "lib/model.h"
#include "lib/result.h"
#include "lib/warning_listener.h"

namespace edrive::test {

// Index of the recorded sample closest to time t.
inline std::size_t sample_at(const Result& r, double t) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < r.num_samples(); ++k)
    if (std::abs(r.times()[k] - t) < std::abs(r.times()[best] - t)) best = k;
  return best;
}

inline double at(const Result& r, const std::string& name, double t) {
  return r.value(sample_at(r, t), r.column_index(name));
}

// One component evaluated at its local slot values `y` as one occasion counted in `log` (the framework does it
// for the whole model, into the log of a workspace, in Model::count_warning_occasion).
inline void count_local_occasion(const Component& c, const Model& m, WarningLog& log, const std::vector<double>& y,
                                 const std::string& where) {
  std::vector<double> yp(y.size()), r(static_cast<std::size_t>(c.num_rows()));
  std::vector<int> modes(c.modes().size());
  for (std::size_t k = 0; k < modes.size(); ++k) modes[k] = c.modes()[k].initial;
  {
    const WarningListener listen(m, log);
    c.local_residual(0.0, y.data(), yp.data(), m.parameters().data() + c.param_base(), modes.data(), r.data());
  }
  log.count_occasion(Occasion::OperatingPoint, where);
}

// The entry of `log` whose message contains `fragment`; nullptr if none.
inline const WarningEntry* find_warning(const WarningLog& log, const std::string& fragment) {
  for (const auto& e : log.entries())
    if (e.message.find(fragment) != std::string::npos) return &e;
  return nullptr;
}

// Expects `f` to throw E with every fragment in its message.
template <class E>
void expect_error(const std::function<void()>& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const E& e) {
    const std::string msg = e.what();
    for (const auto& frag : fragments) EXPECT_NE(msg.find(frag), std::string::npos) << "'" << frag << "' not in: " << msg;
  }
}

// The command-line tool (EDRIVE_CLI) run with `args`: exit code and the combined stdout + stderr.
struct CliRun {
  int code = 0;
  std::string output;
};

// A command-line error: exit code 1..127 (neither success nor a crash: a signal gives -1 from run_cli, or
// 128 + signal through a shell) and every fragment in the output.
inline void expect_cli_error(const CliRun& r, const std::vector<std::string>& fragments) {
  EXPECT_GE(r.code, 1) << r.output;
  EXPECT_LE(r.code, 127) << r.output;
  for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << "expected '" << f << "' in: " << r.output;
}

#ifdef EDRIVE_CLI
inline CliRun run_cli(const std::string& args) {
  const std::string cmd = std::string(EDRIVE_CLI) + " " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) {
    r.code = -1;
    return r;
  }
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
#endif

}  // namespace edrive::test
