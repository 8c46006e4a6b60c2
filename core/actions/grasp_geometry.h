// Hand frames computed from descriptors: where to grasp an object, the approach point above
// it, and where to put the hand so a held object bumps gently onto a station (thesis 3.4.1).
#ifndef MEND_CORE_ACTIONS_GRASP_GEOMETRY_H_
#define MEND_CORE_ACTIONS_GRASP_GEOMETRY_H_

#include "core/actions/action_tuning.h"
#include "core/operative/hand_frame.h"
#include "core/world/descriptors.h"

namespace mend::core {

// `v` projected on the horizontal plane and normalised; `fallback` when that is near zero.
Vec3 HorizontalUnit(const Vec3& v, const Vec3& fallback);

// Where the fingertips of `hand` are: tuning.fingertip_beyond_grasp along its approach vector.
Vec3 Fingertips(const HandFrame& hand, const ActionTuning& tuning);

// How far the point `p` lies outside the object's believed extent: a vertical cylinder of the
// object's width about its location, from its support level to its top (m; 0 inside).
double DistanceFromObject(const Vec3& p, const ObjectDescriptor& object);

// The lowest grasp centre: the fingertips tuning.fingertip_above_support above the object's
// believed support level.
double LowestGraspHeight(const ObjectDescriptor& object, const ActionTuning& tuning);

// MOVE-HAND-TO-GRASP's frame: at the object's location, its height clipped to at least
// LowestGraspHeight; approach straight down (0, 0, -1); sliding along the grasp direction the
// vision system suggests (3.4.1 1a).
HandFrame GraspFrame(const ObjectDescriptor& object, const ActionTuning& tuning);

// APPROACH's frame: the grasp frame raised to tuning.approach_height above the object's top.
HandFrame AboveFrame(const ObjectDescriptor& object, const ActionTuning& tuning);

// APPROACH's frame, the approach point of LOCATE-RELATIVE-TO-HAND (3.4.2): above the object
// by `look_height`, `look_beyond` further from the stereo head and `look_aside` across that
// line toward the waist axis, fingers pointing down.
HandFrame ApproachFrame(const ObjectDescriptor& object, const ActionTuning& tuning);

// TRANSPORT's final frame: above the station's centre at the height that puts the held
// object's bottom tuning.place_clearance above the station top, from GRASP-HEIGHT and the
// object's support level when it was grasped (3.3.1, 3.4.1 1d); the hand keeps `hand`'s
// orientation.
HandFrame PlaceFrame(const StationDescriptor& station, const HandDescriptor& hand,
                     const ObjectDescriptor& object, const ActionTuning& tuning);

// `from` with its position's z replaced by `z`.
HandFrame AtHeight(const HandFrame& from, double z);

// `frame` with its position replaced by `position`.
HandFrame AtPosition(HandFrame frame, const Vec3& position);

// The horizontal unit of `hand`'s sliding vector, and the one across it (PISV, approach x
// sliding): the directions the MOA-ROUTINEs' probes move the hand in.
Vec3 HorizontalSliding(const HandFrame& hand);
Vec3 HorizontalPisv(const HandFrame& hand);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_GRASP_GEOMETRY_H_
