// Table contacts of polygon objects. Near the table's edges an object
// touches the table through the bottom ring of its edge capsules, whose
// support along the line where an edge crosses the table edge keeps an
// overhanging object with its centre of mass on the table from tipping.
// Away from the edges a capsule lying flat touches the table only at its
// two ends, so every corner makes two identical contacts; one sphere per
// corner (model_xml.h: vertex_impedance) makes the same contact once. On a
// disc's ring of 12, every other corner's sphere carries its skipped
// neighbour's pair too (the same ring radius, so the same friction torque
// against turning). Switched per awake object every step from its
// footprint box; a sleeper does not move, so its mode stays right.
#include "model_xml.h"
#include "sim_impl.h"

namespace flatslide {

namespace {
// m: a footprint box this close to a table edge takes the capsule contacts.
// Far more than an object moves in a step (the pad drags at 0.1 m/s).
constexpr double kEdgeZone = 0.01;
}  // namespace

bool Simulator::Impl::near_table_edge(int i) const {
  const Rect t = scene.table.rect();
  const Rect& b = bounds[i];
  return b.x_min < t.x_min + kEdgeZone || b.x_max > t.x_max - kEdgeZone ||
         b.y_min < t.y_min + kEdgeZone || b.y_max > t.y_max - kEdgeZone;
}

void Simulator::Impl::apply_contype(int i) {
  const sim_internal::ObjectSlot& s = slots[i];
  const std::vector<int>& types = at_edge[i] ? s.contype : s.contype_inner;
  for (int g = s.geom_begin; g < s.geom_end; ++g) {
    model->geom_contype[g] = types[g - s.geom_begin];
  }
}

void Simulator::Impl::update_table_contacts() {
  if (!config.physics.vertex_table_contacts) return;
  for (size_t i = 0; i < slots.size(); ++i) {
    if (asleep[i] || frozen[i]) continue;
    const int k = static_cast<int>(i);
    const bool edge = near_table_edge(k);
    if (edge == at_edge[i]) continue;
    at_edge[i] = edge;
    apply_contype(k);
  }
}

}  // namespace flatslide
