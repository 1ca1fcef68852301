// The per-edge effects table's one list of columns.
#include "analysis/interaction_types.h"
#include "analysis/mode_effects.h"

namespace modescope {

ColumnTable<EffectRow> EffectTableColumns(int modes) {
  ColumnTable<EffectRow> t;
  auto integer = [&](const char* name, auto get) {
    t.push_back({name, CellKind::kInt, 0, [get](const EffectRow& r, Cell& c) { c.integer = get(r); }, nullptr});
  };
  auto text = [&](const char* name, auto get) {
    t.push_back({name, CellKind::kText, 0, [get](const EffectRow& r, Cell& c) { c.text = get(r); }, nullptr});
  };
  text("scene", [](const EffectRow& r) { return r.scene; });
  integer("frame", [](const EffectRow& r) { return r.frame; });
  integer("agent", [](const EffectRow& r) { return r.agent; });
  integer("neighbor", [](const EffectRow& r) { return r.neighbor; });
  integer("mode", [](const EffectRow& r) { return r.mode + 1; });
  text("scenario", [](const EffectRow& r) { return std::string(Name(r.rel.scenario)); });
  text("interaction", [](const EffectRow& r) {
    return std::string(r.interaction >= 0 ? Name(static_cast<InteractionType>(r.interaction)) : "-");
  });
  constexpr std::pair<const char*, double EffectParts::*> kParts[] = {
      {"final_m", &EffectParts::final_m}, {"path_m", &EffectParts::path_m}, {"away_m", &EffectParts::away_m},
      {"along_m", &EffectParts::along_m}, {"side_m", &EffectParts::side_m}};
  for (int g = 0; g <= modes; ++g) {
    const std::string counterfactual = g < modes ? "mode" + std::to_string(g + 1) : "own";
    for (const auto& [part, field] : kParts)
      t.push_back({counterfactual + "_" + part, CellKind::kReal, 5,
                   [g, field = field](const EffectRow& r, Cell& c) { c.real = r.effect[g].*field; }, nullptr});
  }
  return t;
}

}  // namespace modescope
