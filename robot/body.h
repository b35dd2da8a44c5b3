// body.h: the Khepera's body as the arena sees it: its radius, and how far from its centre any
// of its queries (sensors and body) reaches.
#ifndef CODI_ROBOT_BODY_H_
#define CODI_ROBOT_BODY_H_

namespace codi::robot {

inline constexpr double kBodyRadius = 27.5;  // mm (55 mm body)
// Every query the robot makes (sensors and body) reaches at most kReach mm from its centre.
inline constexpr double kReach = 90.0;

}  // namespace codi::robot

#endif  // CODI_ROBOT_BODY_H_
