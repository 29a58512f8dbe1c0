#include "lib/result.h"

#include <fstream>

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/model.h"

namespace edrive {

Result::Result(const Model& model) : model_(&model), num_unknowns_(static_cast<std::size_t>(model.size())) {
  for (const auto* list : {&model.unknowns(), &model.eliminated()}) {
    for (const auto& u : *list) {
      names_.push_back(u.name);
      units_.push_back(u.unit);
    }
  }
}

void Result::reserve(std::size_t samples) {
  times_.reserve(samples);
  data_.reserve(samples * names_.size());
}

void Result::append(Workspace& ws, double t, const double* y, const double* yp) {
  times_.push_back(t);
  if (model_ == nullptr) {
    data_.insert(data_.end(), y, y + names_.size());
    return;
  }
  data_.insert(data_.end(), y, y + num_unknowns_);
  data_.resize(data_.size() + (names_.size() - num_unknowns_));
  model_->eliminated_values(ws, t, y, yp, data_.data() + data_.size() - (names_.size() - num_unknowns_));
  model_->count_warning_occasion(ws, Occasion::OutputTime, [t] { return fmt::format("t = {:g} s", t); }, t, y);
}

int Result::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  throw ModelError(fmt::format("result has no variable '{}'", name));
}

std::vector<double> Result::column(const std::string& name) const {
  const int c = column_index(name);
  std::vector<double> out(times_.size());
  for (std::size_t k = 0; k < times_.size(); ++k) out[k] = value(k, c);
  return out;
}

double Result::final_value(const std::string& name) const {
  if (times_.empty()) throw ModelError("result is empty");
  return value(times_.size() - 1, column_index(name));
}

void Result::write_csv(const std::string& path) const {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(fmt::format("{}: cannot open for writing", path));
    out << "time [s]";
    for (std::size_t i = 0; i < names_.size(); ++i) out << ',' << names_[i] << " [" << units_[i] << ']';
    out << '\n';
    for (std::size_t k = 0; k < times_.size(); ++k) {
      out << fmt::format("{:.10g}", times_[k]);
      for (std::size_t i = 0; i < names_.size(); ++i) out << fmt::format(",{:.12g}", value(k, static_cast<int>(i)));
      out << '\n';
    }
    if (!out) throw InputError(fmt::format("{}: write failed", path));
  }
  // Nothing half-written: rename only a complete file.
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(fmt::format("{}: cannot rename from {}", path, tmp));
}

}  // namespace edrive
