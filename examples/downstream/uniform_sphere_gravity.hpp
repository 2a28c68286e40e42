// gravity.uniform_sphere: a component from outside the tidesurf sources. The body's mass as a
// homogeneous sphere about its centre of mass; it shows what a new gravity model needs: a
// GravityField (potential, acceleration, Laplacian at a point) and a GravityComponentBase that
// builds it from the body model. The base evaluates it at the facet centroids and publishes it.
#pragma once

#include "components/gravity/gravity_component_base.hpp"
#include "components/gravity/gravity_field.hpp"

namespace sphere {

/// U = GM / r outside, GM (3 R^2 - r^2) / (2 R^3) inside; a = grad U; del^2 U = -3 GM / R^3
/// inside (= -4 pi G rho), 0 outside. Continuous with its gradient at r = R.
class UniformSphereField : public tidesurf::GravityField {
 public:
  UniformSphereField(double gm, double radius) : gm_(gm), radius_(radius) {}
  using tidesurf::GravityField::evaluate;
  tidesurf::FieldValue evaluate(const tidesurf::Vec3& r) const override;
  std::string describe() const override { return "uniform_sphere"; }

 private:
  double gm_, radius_;
};

class UniformSphereGravity : public tidesurf::GravityComponentBase {
 public:
  using tidesurf::GravityComponentBase::GravityComponentBase;
  static tidesurf::ComponentInfo info();

 protected:
  std::shared_ptr<const tidesurf::GravityField> make_field(const tidesurf::BodyModel& body) const override;
};

}  // namespace sphere
