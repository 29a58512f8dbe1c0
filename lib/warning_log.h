// The warning log of a run: what components report (a correlation used outside its validity, a table
// evaluated beyond its grid), each distinct warning kept once with the number of occasions it occurred at.
//
// An occasion is a state the user sees: an operating point of a steady-state map (its converged solution) or
// an output time of a transient run (the recorded state). The log listens only while the model evaluates its
// components at such a state (Model::count_warning_occasion); reports from the solver's trial states (Newton
// iterates, rejected steps, the structural probe) are not heard, so a warning counts where the result holds.
//
// The log of a run lives in its Workspace (lib/workspace.h); a WarningListener (lib/warning_listener.h) lets the
// components report into it while the model evaluates them at an occasion.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace edrive {

// MeasuredRow: a row of a measured file held against the data (a rating, the envelope it implies).
enum class Occasion { OperatingPoint, OutputTime, MeasuredRow };
std::string to_string(Occasion o);  // "operating point", "output time", "measured row"

struct WarningEntry {
  std::string source;   // full name of the reporting component (or property model)
  std::string message;  // a fixed text: the same message at every occasion is one warning
  Occasion occasion = Occasion::OperatingPoint;
  int count = 0;        // occasions it occurred at
  std::string first;    // the first such occasion, and the values reported there
};

class WarningLog {
 public:
  bool listening() const { return listening_; }
  void listen(bool on) { listening_ = on; }
  // Records `message` from `source` for the occasion being evaluated (ignored while not listening).
  // `detail`: the values at this evaluation (kept for the first occasion only).
  void report(std::string_view source, std::string_view message, std::string detail = {});
  bool has_pending() const { return !pending_.empty(); }
  // Closes the occasion at `where` (e.g. "t = 12.5 s"): each warning reported since counts once there.
  void count_occasion(Occasion kind, const std::string& where);
  // Adds another log (another model of the same run): counts and occasions add up.
  void merge(const WarningLog& other);
  void clear();

  const std::vector<WarningEntry>& entries() const { return entries_; }
  int occasions(Occasion kind) const { return occasions_[static_cast<int>(kind)]; }

 private:
  struct Pending {
    std::string source, message, detail;
  };
  WarningEntry& entry(const std::string& source, const std::string& message, Occasion kind);

  bool listening_ = false;
  std::vector<Pending> pending_;
  std::vector<WarningEntry> entries_;
  int occasions_[3] = {0, 0, 0};
};

// "warning (at 22 of 136 operating points, first at ...): <source>: <message>", one line per entry.
std::vector<std::string> warning_lines(const WarningLog& log);

}  // namespace edrive
