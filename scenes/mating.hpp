#pragma once
// The `mating:` key of a scene: one MatingMonitor that watches a lowered body land on another
// (R4: the turbine's bottom flange on the spar top) and reports seed 002 Table 6's figures.
//
//   mating:
//     name: flange                       # channel prefix and summary subject (default mating)
//     body_a: turbine                    # the lowered body
//     point_a: [0, 0, 0]                 # its mating point in its frame [m]
//     body_b: spar                       # the receiving body
//     point_b: [0, 0, 21.15]             # [m]
//     contact_channels: [bumper_1.force, ...]  # force channels summed into the contact force [N]
//     contact_force: 0                   # in contact while the sum exceeds this [N]
//     paid_out_channel: main_wire.paid_out     # optional [m]
//     from: 0                            # maxima from this time on [s]

#include "crane/mating.hpp"
#include "scenes/reader.hpp"

namespace moonpool::scene {

// r: the `mating:` mapping; throws Error (file:line, key path) on the first problem
crane::MatingDef readMating(Reader& r);

}  // namespace moonpool::scene
