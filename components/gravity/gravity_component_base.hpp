// What every gravity.* component does: build its field from body.model, evaluate it once at the
// facet centroids (self-gravity is fixed in the body frame), and publish both.
#pragma once

#include "components/body/body_channels.hpp"
#include "components/channels/shared_channels.hpp"
#include "components/gravity/gravity_channels.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class GravityComponentBase : public Component {
 public:
  using Component::Component;
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  std::vector<std::string> summary() const override;
  /// Parameters common to every gravity model (the centroid cache).
  static void declare_common(ParameterSet& p);
  /// Ports common to every gravity model.
  static std::vector<Port> gravity_inputs();
  static std::vector<Port> gravity_outputs();

 protected:
  virtual std::shared_ptr<const GravityField> make_field(const BodyModel& body) const = 0;

 private:
  Input<BodyModelPtr> body_;
  std::shared_ptr<ConstantSignal<GravityFieldPtr>> field_signal_;
  std::shared_ptr<ConstantSignal<FacetField<Vec3>>> gravity_signal_;
  std::shared_ptr<ConstantSignal<FacetField<double>>> potential_signal_;
  std::string description_;
  double build_s_ = 0, eval_s_ = 0;
  size_t facets_ = 0;
  bool cached_ = false;
};

}  // namespace tidesurf
