// output.facets_csv: one row per facet (input order) with its geometry and every per-facet
// quantity the run produced: DIR/facets.csv.
#pragma once

#include "components/output/facet_columns.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class FacetsCsvWriter : public Component {
 public:
  using Component::Component;
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void finalize() override;
  std::vector<std::string> summary() const override;
  std::vector<std::string> output_files() const override;

 private:
  FacetColumnSource source_;
};

}  // namespace tidesurf
