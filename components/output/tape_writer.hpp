// output.tape: every facet's net surface acceleration in its local patch frame at every sync
// time, written once to DIR/tape.bin (format: components/surface/tape_format.hpp) with its
// metadata in DIR/tape.json, for the DEM patches to read back (Tape::read).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/body/body_channels.hpp"
#include "components/channels/shared_channels.hpp"
#include "components/surface/surface_channels.hpp"
#include "components/surface/tape_format.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class TapeOutput : public Component {
 public:
  TapeOutput(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  void advance(double t_from, double t_to) override;
  void finalize() override;
  std::vector<std::string> summary() const override;
  std::vector<std::string> output_files() const override;

 private:
  void record(double t);
  Input<BodyModelPtr> body_;
  Input<FacetField<Vec3>> accel_;
  Input<Quat> attitude_;   // optional: orientation metadata
  Input<Vec3> earth_;      // optional: Earth's direction in the body frame at t = 0
  std::string path_, json_path_, body_source_;
  std::vector<PatchFrame> frames_;
  std::vector<Vec3> row_;
  std::unique_ptr<TapeWriter> writer_;
  double t0_ = 0.0, t_last_ = 0.0;
  std::size_t flat_facets_ = 0, bytes_ = 0, samples_ = 0;
};

}  // namespace tidesurf
