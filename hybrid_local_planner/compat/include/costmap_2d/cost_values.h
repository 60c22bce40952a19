/**
 * @file cost_values.h
 * @brief The special cost values of a costmap_2d grid (compatibility subset).
 */
#ifndef COSTMAP_2D_COST_VALUES_H_
#define COSTMAP_2D_COST_VALUES_H_

namespace costmap_2d
{
/** @brief A cell about which nothing is known. */
static const unsigned char NO_INFORMATION = 255;
/** @brief A cell that holds an obstacle. */
static const unsigned char LETHAL_OBSTACLE = 254;
/** @brief A cell closer to an obstacle than the robot's inscribed radius. */
static const unsigned char INSCRIBED_INFLATED_OBSTACLE = 253;
/** @brief A cell known to be free. */
static const unsigned char FREE_SPACE = 0;
}  // namespace costmap_2d

#endif  // COSTMAP_2D_COST_VALUES_H_
