#include "lib/warning_log.h"

#include <fmt/format.h>

namespace edrive {

std::string to_string(Occasion o) {
  switch (o) {
    case Occasion::OperatingPoint: return "operating point";
    case Occasion::OutputTime: return "output time";
    default: return "measured row";
  }
}

void WarningLog::report(std::string_view source, std::string_view message, std::string detail) {
  if (!listening_) return;
  // One evaluation of the model may report the same warning from several equations: keep the first.
  for (const auto& p : pending_)
    if (p.source == source && p.message == message) return;
  pending_.push_back({std::string(source), std::string(message), std::move(detail)});
}

WarningEntry& WarningLog::entry(const std::string& source, const std::string& message, Occasion kind) {
  for (auto& e : entries_)
    if (e.occasion == kind && e.source == source && e.message == message) return e;
  WarningEntry e;
  e.source = source;
  e.message = message;
  e.occasion = kind;
  entries_.push_back(std::move(e));
  return entries_.back();
}

void WarningLog::count_occasion(Occasion kind, const std::string& where) {
  ++occasions_[static_cast<int>(kind)];
  for (auto& p : pending_) {
    WarningEntry& e = entry(p.source, p.message, kind);
    if (e.count++ == 0) e.first = p.detail.empty() ? where : where + ": " + p.detail;
  }
  pending_.clear();
}

void WarningLog::merge(const WarningLog& other) {
  for (const auto& o : other.entries_) {
    WarningEntry& e = entry(o.source, o.message, o.occasion);
    if (e.count == 0) e.first = o.first;
    e.count += o.count;
  }
  for (int k = 0; k < 3; ++k) occasions_[k] += other.occasions_[k];
}

void WarningLog::clear() {
  pending_.clear();
  entries_.clear();
  occasions_[0] = occasions_[1] = occasions_[2] = 0;
}

std::vector<std::string> warning_lines(const WarningLog& log) {
  std::vector<std::string> out;
  for (const auto& e : log.entries())
    out.push_back(fmt::format("warning (at {} of {} {}s, first at {}): {}: {}", e.count, log.occasions(e.occasion),
                              to_string(e.occasion), e.first, e.source, e.message));
  return out;
}

}  // namespace edrive
