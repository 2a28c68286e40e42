// The DEM patch parameters, declared once and shared by dem.patch and study.resurfacing.
#pragma once

#include "components/dem/patch/patch_protocol.hpp"
#include "framework/parameters.hpp"

namespace tidesurf {

/// Declare the bed, contact, protocol and observer parameters (defaults: the seed study).
void declare_patch_parameters(ParameterSet& p);
/// Build the protocol from validated parameters (`cache_dir` default: DIR/bed_cache).
dem::PatchProtocol patch_protocol_from(const Parameters& p, const std::string& out_dir);
/// Whether a declared key changes nothing at these parameters: the active set's keys while it
/// is off (sleep_speed 0), pile_gravity_scale on a poured bed. A table's DEM digest leaves such
/// keys out, so declaring them did not change the digest of tables computed before (pile_grains
/// is inert on a poured bed too, but tables were keyed with it before this rule).
bool inert_patch_key(const std::string& key, const Parameters& p);

}  // namespace tidesurf
