#include "models/diagnose/selection_confounding.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "models/diagnose/confounding.h"

namespace edrive::diagnose {

namespace {

bool contains(const std::vector<int>& v, int e) { return std::find(v.begin(), v.end(), e) != v.end(); }

// Member j fitted with the selected effects outside its group (`others`), which stay in every member's fit.
ConfoundMember group_member(const SelectionContext& ctx, const Linearisation& fin, const std::vector<int>& others, int j) {
  ConfoundMember cm;
  cm.effect = j;
  cm.selected = contains(fin.sel, j);
  std::vector<int> Q = others;
  Q.push_back(j);
  const SubsetFit fit = fit_subset(*fin.g, Q);
  if (!fit.ok) {
    cm.beta = cm.se = std::numeric_limits<double>::quiet_NaN();
    cm.cv_error = std::numeric_limits<double>::infinity();
    return cm;
  }
  const auto last = static_cast<Eigen::Index>(Q.size()) - 1;
  cm.beta = absolute_betas(fin, Q, fit.beta).back();
  cm.se = std::sqrt(fit.covariance(last, last)) * std::max(1.0, std::sqrt(fit.chi2 / static_cast<double>(ctx.n - static_cast<Eigen::Index>(Q.size()))));
  cm.cv_error = cv_error(*fin.g, Q);
  cm.plausible = plausible(ctx.effect(j), cm.beta);
  return cm;
}

// The pairs above the threshold with both effects in the group, highest |cos| first.
std::vector<SignaturePair> pairs_inside(const std::vector<SignaturePair>& pairs, const std::vector<int>& members, double threshold) {
  std::vector<SignaturePair> inside;
  for (const auto& p : pairs)
    if (p.abs_cos > threshold && contains(members, p.a) && contains(members, p.b)) inside.push_back(p);
  std::stable_sort(inside.begin(), inside.end(), [](const SignaturePair& a, const SignaturePair& b) { return a.abs_cos > b.abs_cos; });
  return inside;
}

// For a group with a selected member: only what separates the selected effect from its stand-ins.
std::vector<std::string> separating_measurements(const SelectionContext& ctx, const std::vector<SignaturePair>& inside,
                                                 const std::vector<int>& selected, bool contains_selected) {
  std::vector<std::string> out;
  for (const auto& p : inside) {
    if (contains_selected && !contains(selected, p.a) && !contains(selected, p.b)) continue;
    const std::string m = separating_measurement(ctx.effect(p.a), ctx.effect(p.b));
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

std::string group_message(const SelectionContext& ctx, const ConfoundGroup& cg, std::size_t n_pairs) {
  std::vector<std::string> ids;
  for (const auto& cm : cg.members) ids.push_back(ctx.effect(cm.effect).id);
  return fmt::format("{}: alike on these points (|cos| {:.4f}{} after projecting out the other selected effects): their sum is "
                     "determined, the split is not",
                     fmt::join(ids, " ~ "), cg.max_abs_cos, n_pairs > 1 ? fmt::format(" .. {:.4f}", cg.min_abs_cos) : "");
}

ConfoundGroup confound_group(const SelectionContext& ctx, const Linearisation& fin, const std::vector<SignaturePair>& pairs,
                             const std::vector<int>& members, const BootstrapInclusion& inclusion) {
  ConfoundGroup cg;
  std::vector<int> others;
  for (int s : fin.sel)
    if (!contains(members, s)) others.push_back(s);
  for (int j : members) {
    cg.members.push_back(group_member(ctx, fin, others, j));
    cg.contains_selected = cg.contains_selected || cg.members.back().selected;
  }
  std::stable_sort(cg.members.begin(), cg.members.end(), [](const ConfoundMember& a, const ConfoundMember& b) {
    if (a.plausible != b.plausible) return a.plausible;
    return a.cv_error < b.cv_error;
  });
  cg.inclusion_probability = inclusion.of_any(members);
  const std::vector<SignaturePair> inside = pairs_inside(pairs, members, ctx.options.confound_cos);
  cg.max_abs_cos = inside.front().abs_cos;
  cg.min_abs_cos = inside.back().abs_cos;
  cg.separating_measurements = separating_measurements(ctx, inside, fin.sel, cg.contains_selected);
  cg.message = group_message(ctx, cg, inside.size());
  return cg;
}

std::vector<std::string> span_warnings(const SelectionContext& ctx, const Eigen::MatrixXd& A_fin, const std::vector<int>& S) {
  std::vector<std::string> w;
  if (S.size() < 2) return w;
  for (Eigen::Index j = 0; j < ctx.m; ++j) {
    const int e = static_cast<int>(j);
    if (!ctx.usable[static_cast<std::size_t>(j)] || contains(S, e)) continue;
    const double c = span_cosine(A_fin, e, S);
    if (c > ctx.options.confound_cos)
      w.push_back(fmt::format("the signature of '{}' lies within the span of the selected set (|cos| {:.3f}): it could replace a "
                              "combination of them",
                              ctx.effect(e).id, c));
  }
  return w;
}

}  // namespace

ConfoundingOutcome find_confounding(const SelectionContext& ctx, const Linearisation& fin, const BootstrapInclusion& inclusion) {
  const Options& o = ctx.options;
  const std::vector<int>& S = fin.sel;
  const Eigen::MatrixXd A_fin = ctx.weighted(*fin.J_W);
  const std::vector<SignaturePair> pairs = signature_cosines(A_fin, S, ctx.usable, std::sqrt(std::max(0.0, 1.0 - o.confound_cos * o.confound_cos)));
  ConfoundingOutcome out;
  for (const auto& members : confounded_groups(pairs, static_cast<int>(ctx.m), o.confound_cos))
    out.groups.push_back(confound_group(ctx, fin, pairs, members, inclusion));
  std::stable_sort(out.groups.begin(), out.groups.end(), [](const ConfoundGroup& a, const ConfoundGroup& b) {
    if (a.contains_selected != b.contains_selected) return a.contains_selected;
    return a.max_abs_cos > b.max_abs_cos;
  });
  out.warnings = span_warnings(ctx, A_fin, S);
  out.collinearity_index = collinearity_index(A_fin, S);
  out.collinearity_verdict = out.collinearity_index > 20.0 ? "not identifiable" : out.collinearity_index > 10.0 ? "warning" : "ok";
  if (out.collinearity_index > 10.0)
    out.warnings.push_back(fmt::format("collinearity index of the selected set {:.1f} ({}: above 10 warn, above 20 not identifiable)",
                                       out.collinearity_index, out.collinearity_verdict));
  return out;
}

}  // namespace edrive::diagnose
