#include "post/element_fields.hpp"

#include "element/fibre_measures.hpp"
#include "element/surface_strain.hpp"

namespace fg {
namespace {

void resize_all(ElementFields& f, std::size_t n) {
  f.nodes.resize(n);
  f.displacement.resize(n);
  f.normal.resize(n);
  f.area.resize(n);
  f.green_strain.resize(n);
  f.principal_green_strain.resize(n);
  f.principal_green_strain_2.resize(n);
  f.principal_stretch.resize(n);
  f.principal_eng_strain.resize(n);
  f.principal_direction.resize(n);
  for (int a = 0; a < 2; ++a)
    for (auto* v : {&f.fibre_stretch[a], &f.fibre_strain[a], &f.fibre_force[a], &f.fibre_piola[a]})
      v->resize(n);
  for (auto& v : f.segment_stretch) v.resize(n);
  f.fibre_normal.resize(n);
  f.fold_angle_deg.resize(n);
}

SpringState spring_state(const Segment& s, const Eigen::Matrix3Xd& X) {
  return {(X.col(s.j) - X.col(s.i)).norm(), s.rest_length, s.stiffness};
}

}  // namespace

void compute_element_fields(const PostModel& model, const Eigen::Matrix3Xd& X, ElementFields& f) {
  const Network& net = *model.network;
  const std::size_t n = net.elements.size();
  resize_all(f, n);
  for (std::size_t k = 0; k < n; ++k) {
    const Element& e = net.elements[k];
    const ElementPoints p = element_points(e, X);

    // Geometry (Eqs. 7-8) and displacement of the rebuilt nodes.
    f.nodes[k] = reconstruct_quad(p, e.recon);
    for (int i = 0; i < 4; ++i) f.displacement[k][i] = f.nodes[k][i] - model.reference_nodes[k][i];
    const Eigen::Vector3d va = quad_vector_area(f.nodes[k]);
    f.area[k] = va.norm();
    f.normal[k] = f.area[k] > 0 ? Eigen::Vector3d(va / f.area[k]) : Eigen::Vector3d::Zero();

    // Surface strain (Appendix A, convected base vectors).
    const SurfaceStrain s = surface_strain(model.reference[k], p);
    f.green_strain[k] = {s.green(0, 0), s.green(1, 1), s.green(2, 2),
                         s.green(0, 1), s.green(1, 2), s.green(0, 2)};
    f.principal_green_strain[k] = s.principal_green;
    f.principal_green_strain_2[k] = s.principal_green_2;
    f.principal_stretch[k] = stretch_from_green(s.principal_green);
    f.principal_eng_strain[k] = f.principal_stretch[k] - 1;
    f.principal_direction[k] = s.principal_direction;

    // Fibre measures (Section 2.3.1).
    std::array<SpringState, 4> springs;
    for (int i = 0; i < 4; ++i) {
      springs[i] = spring_state(net.segments[model.springs[k][i]], X);
      f.segment_stretch[i][k] = springs[i].stretch();
    }
    for (int a = 0; a < 2; ++a) {
      const FibreMeasures m =
          fibre_measures(springs[2 * a], springs[2 * a + 1], model.thickness[k], e.area);
      f.fibre_stretch[a][k] = m.stretch;
      f.fibre_strain[a][k] = m.strain;
      f.fibre_force[a][k] = m.force;
      f.fibre_piola[a][k] = m.piola;
    }
  }
  // Crimping (issue 8): needs the neighbours' normals, so after the element loop.
  fold_angles_deg(net, model.neighbours, X, f.fibre_normal, f.fold_angle_deg);
}

ElementFields compute_element_fields(const PostModel& model, const Eigen::Matrix3Xd& X) {
  ElementFields f;
  compute_element_fields(model, X, f);
  return f;
}

std::vector<NamedField> scalar_fields(const ElementFields& f) {
  return {{"area", "m^2", &f.area},
          {"principal_green_strain", "-", &f.principal_green_strain},
          {"principal_green_strain_2", "-", &f.principal_green_strain_2},
          {"principal_stretch", "-", &f.principal_stretch},
          {"principal_eng_strain", "-", &f.principal_eng_strain},
          {"fibre1_stretch", "-", &f.fibre_stretch[0]},
          {"fibre1_strain", "-", &f.fibre_strain[0]},
          {"fibre1_force", "N", &f.fibre_force[0]},
          {"fibre1_piola", "Pa", &f.fibre_piola[0]},
          {"fibre2_stretch", "-", &f.fibre_stretch[1]},
          {"fibre2_strain", "-", &f.fibre_strain[1]},
          {"fibre2_force", "N", &f.fibre_force[1]},
          {"fibre2_piola", "Pa", &f.fibre_piola[1]},
          {"fold_angle_deg", "deg", &f.fold_angle_deg},
          {"segment_a1c_stretch", "-", &f.segment_stretch[0]},
          {"segment_ca3_stretch", "-", &f.segment_stretch[1]},
          {"segment_b1c_stretch", "-", &f.segment_stretch[2]},
          {"segment_cb3_stretch", "-", &f.segment_stretch[3]}};
}

std::vector<NamedField> surface_fields(const ElementFields& f) {
  auto all = scalar_fields(f);
  all.resize(all.size() - 4);  // the segment stretches are in the fibres file, per segment
  return all;
}

void compute_segment_fields(const PostModel& model, const Eigen::Matrix3Xd& X, SegmentFields& f) {
  const Network& net = *model.network;
  const std::size_t n = net.segments.size();
  f.length.resize(n);
  f.stretch.resize(n);
  f.force.resize(n);
  f.stress.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const SpringState s = spring_state(net.segments[k], X);
    f.length[k] = s.length;
    f.stretch[k] = s.stretch();
    f.force[k] = s.force();
    f.stress[k] = model.segment_chord[k] >= 0
                      ? chord_stress(s, net.chords[model.segment_chord[k]].area)
                      : 0.0;
  }
}

SegmentFields compute_segment_fields(const PostModel& model, const Eigen::Matrix3Xd& X) {
  SegmentFields f;
  compute_segment_fields(model, X, f);
  return f;
}

}  // namespace fg
