// The words of a gearbox data file (docs/gearbox-template.md) and what each one means. Where a component defines
// the concept (BearingType, MeshLossMethod, ...) the word means its enum value directly; the choices that only
// the builder makes (which churning component, which immersion data, which thermal node) have enums here.
// The table order is the order of "allowed: ..." in the reader's error messages.
#pragma once

#include "components/losses/bearing_geometry.h"
#include "components/losses/gear_pair.h"
#include "components/losses/helical_gear_geometry.h"
#include "components/losses/shaft_statics.h"
#include "models/gearbox/word_table.h"

namespace edrive::gearbox {

// Which churning component models the dipping gear.
enum class ChurningLaw {
  Changenet,   // ChurningChangenet: gear side + teeth paddling (physics.md 6.2)
  IsoTr14179,  // ChurningIsoTr14179: splash model (physics.md 6.1)
};

// Where the immersion depth of the dipping gear comes from.
enum class ImmersionModel {
  Given,            // depth_mm
  RectangularSump,  // sump_length_mm, sump_width_mm, sump_floor_below_axis_mm and the oil volume
};

// The node of the thermal network every loss heat port is joined to (docs/thermal.md).
enum class LossHeatNode { Steel, Oil };

inline constexpr WordTable<gear::GearHand, 2> kGearHandWords{{
    {"right", gear::GearHand::Right},
    {"left", gear::GearHand::Left},
}};

inline constexpr WordTable<MeshLossMethod, 2> kMeshLossMethodWords{{
    {"niemann", MeshLossMethod::Niemann},
    {"sliding_rolling", MeshLossMethod::SlidingRolling},
}};

inline constexpr WordTable<gear::GearLossFactorForm, 3> kGearLossFactorFormWords{{
    {"ohlendorf", gear::GearLossFactorForm::Ohlendorf},
    {"rigid_sharing", gear::GearLossFactorForm::RigidSharing},
    {"uniform", gear::GearLossFactorForm::Uniform},
}};

// TaperedRollerPair (two bearings at one location) has no word: a data file lists both bearings.
inline constexpr WordTable<BearingType, 3> kBearingTypeWords{{
    {"deep_groove_ball", BearingType::DeepGrooveBall},
    {"cylindrical_roller", BearingType::CylindricalRoller},
    {"tapered_roller", BearingType::TaperedRoller},
}};

inline constexpr WordTable<AxialSupport, 4> kAxialSupportWords{{
    {"locating_a", AxialSupport::LocatingA},
    {"locating_b", AxialSupport::LocatingB},
    {"tapered_x", AxialSupport::TaperedX},
    {"tapered_o", AxialSupport::TaperedO},
}};

inline constexpr WordTable<ChurningLaw, 2> kChurningLawWords{{
    {"changenet", ChurningLaw::Changenet},
    {"iso_tr14179", ChurningLaw::IsoTr14179},
}};

inline constexpr WordTable<ImmersionModel, 2> kImmersionModelWords{{
    {"given", ImmersionModel::Given},
    {"rectangular_sump", ImmersionModel::RectangularSump},
}};

inline constexpr WordTable<LossHeatNode, 2> kLossHeatNodeWords{{
    {"steel", LossHeatNode::Steel},
    {"oil", LossHeatNode::Oil},
}};

}  // namespace edrive::gearbox
