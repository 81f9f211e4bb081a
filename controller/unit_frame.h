// The frame a fixture's direction or a boundary is given in, shared by the
// virtual units (virtual_fixture.h) and the boundaries (boundary.h).
#pragma once

#include "controller/enum_names.h"

namespace vfsim {

// The frame a unit's direction is given in. Every tick it is rotated into the
// control frame C: u_C = R_B_tcp^T R_B_F u_F. A base or target unit stays fixed
// in space while the tool turns (the paper's R_TAR^T l); a TCP unit turns with
// the tool (the paper's R_TCP alternative).
enum class UnitFrame { kBase, kTarget, kTcp };
VFSIM_ENUM_NAMES(UnitFrame, kUnitFrameNames,
    {UnitFrame::kBase, "base"}, {UnitFrame::kTarget, "target"}, {UnitFrame::kTcp, "tcp"})

}  // namespace vfsim
