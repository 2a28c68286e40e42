#include "uniform_sphere_gravity.hpp"

#include "framework/registry.hpp"

namespace sphere {

using namespace tidesurf;

FieldValue UniformSphereField::evaluate(const Vec3& r) const {
  const double d = r.norm(), R = radius_;
  FieldValue v;
  if (d >= R) {
    v.potential = gm_ / d;
    v.acceleration = -gm_ / (d * d * d) * r;
    v.laplacian = 0.0;
  } else {
    v.potential = gm_ * (3 * R * R - d * d) / (2 * R * R * R);
    v.acceleration = -gm_ / (R * R * R) * r;
    v.laplacian = -3 * gm_ / (R * R * R);
  }
  return v;
}

ComponentInfo UniformSphereGravity::info() {
  ComponentInfo i;
  i.type = "gravity.uniform_sphere";
  i.summary = "The body's mass as a homogeneous sphere about its centre of mass (an example from outside the sources).";
  i.description =
      "U = GM/r outside the sphere, GM (3R^2 - r^2)/(2R^3) inside; M is the body's mass (shape volume x density), "
      "R the given radius or, by default, the radius of the sphere of the body's volume (so the sphere has the "
      "body's density).";
  declare_common(i.parameters);
  i.parameters.real("radius", "km", "", "Radius of the sphere (default: the body's volume-equivalent radius).")
      .above(0)
      .optional_value();
  i.inputs = gravity_inputs();
  i.outputs = gravity_outputs();
  return i;
}

std::shared_ptr<const GravityField> UniformSphereGravity::make_field(const BodyModel& body) const {
  const double R = params().has("radius") ? params().real("radius") : body.equivalent_radius();
  return std::make_shared<UniformSphereField>(constants::G * body.mass, R);
}

TIDESURF_REGISTER(UniformSphereGravity)

}  // namespace sphere
