/**
 * @file costmap_2d.h
 * @brief costmap_2d::Costmap2D: a 2-D grid of cost values (compatibility subset).
 *
 * Conventions as costmap_2d's: cell (mx, my) covers [origin + m*res, origin + (m+1)*res),
 * the index of a cell is my * size_x + mx, mapToWorld returns the cell centre and worldToMap
 * truncates towards the origin and checks the bounds.
 */
#ifndef COSTMAP_2D_COSTMAP_2D_H_
#define COSTMAP_2D_COSTMAP_2D_H_

#include <vector>

#include <boost/thread/recursive_mutex.hpp>

#include <costmap_2d/cost_values.h>

namespace costmap_2d
{
/** @brief A grid of cost values with a resolution and a world origin. */
class Costmap2D
{
public:
  /** @brief The lock type; move_base holds it around computeVelocityCommands. */
  typedef boost::recursive_mutex mutex_t;

  /**
   * @brief Make a grid.
   * @param cells_size_x Width in cells.
   * @param cells_size_y Height in cells.
   * @param resolution Metres per cell.
   * @param origin_x World x (m) of the outer corner of cell (0, 0).
   * @param origin_y World y (m) of the outer corner of cell (0, 0).
   * @param default_value Value of every cell at the start.
   */
  Costmap2D(unsigned int cells_size_x, unsigned int cells_size_y, double resolution, double origin_x,
            double origin_y, unsigned char default_value = 0);

  /** @brief An empty grid (0 x 0 cells). */
  Costmap2D();

  /** @brief Deep copy, lock not shared. */
  Costmap2D(const Costmap2D& other);

  /** @brief Deep copy, lock not shared. */
  Costmap2D& operator=(const Costmap2D& other);

  virtual ~Costmap2D();

  /** @brief Cost of cell (mx, my); the caller guarantees the cell is inside. */
  unsigned char getCost(unsigned int mx, unsigned int my) const;

  /** @brief Cost of the cell at a linear index. */
  unsigned char getCost(unsigned int index) const;

  /** @brief Set the cost of cell (mx, my); the caller guarantees the cell is inside. */
  void setCost(unsigned int mx, unsigned int my, unsigned char cost);

  /** @brief World coordinates of the centre of cell (mx, my). */
  void mapToWorld(unsigned int mx, unsigned int my, double& wx, double& wy) const;

  /**
   * @brief Cell containing a world point.
   * @return false if the point lies outside the grid (then mx, my are unspecified).
   */
  bool worldToMap(double wx, double wy, unsigned int& mx, unsigned int& my) const;

  /** @brief Cell coordinates of a world point without any bounds check (may be negative). */
  void worldToMapNoBounds(double wx, double wy, int& mx, int& my) const;

  /** @brief Cell coordinates of a world point, clamped into the grid. */
  void worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const;

  /** @brief Linear index of cell (mx, my): my * size_x + mx. */
  inline unsigned int getIndex(unsigned int mx, unsigned int my) const
  {
    return my * size_x_ + mx;
  }

  /** @brief Cell of a linear index. */
  inline void indexToCells(unsigned int index, unsigned int& mx, unsigned int& my) const
  {
    my = index / size_x_;
    mx = index - my * size_x_;
  }

  /** @brief The raw cells, size_x * size_y values in index order. */
  unsigned char* getCharMap() const;

  /** @brief Width in cells. */
  unsigned int getSizeInCellsX() const;
  /** @brief Height in cells. */
  unsigned int getSizeInCellsY() const;
  /** @brief Width in metres, as costmap_2d reports it: (size_x - 1 + 0.5) * resolution. */
  double getSizeInMetersX() const;
  /** @brief Height in metres, as costmap_2d reports it: (size_y - 1 + 0.5) * resolution. */
  double getSizeInMetersY() const;
  /** @brief World x of the outer corner of cell (0, 0). */
  double getOriginX() const;
  /** @brief World y of the outer corner of cell (0, 0). */
  double getOriginY() const;
  /** @brief Metres per cell. */
  double getResolution() const;

  /** @brief A world distance in whole cells, rounded up, never negative. */
  unsigned int cellDistance(double world_dist);

  /** @brief Value used for cells when the grid is reset or resized. */
  void setDefaultValue(unsigned char c)
  {
    default_value_ = c;
  }
  /** @brief Value used for cells when the grid is reset or resized. */
  unsigned char getDefaultValue() const
  {
    return default_value_;
  }

  /** @brief Change size, resolution and origin; every cell takes the default value. */
  void resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x, double origin_y);

  /** @brief Set the cells of [x0, xn) x [y0, yn) to the default value. */
  void resetMap(unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn);

  /**
   * @brief Move the origin, keeping the cells that remain inside the grid at their world place.
   *
   * The new origin is snapped to whole cells; cells that come into view take the default value.
   */
  virtual void updateOrigin(double new_origin_x, double new_origin_y);

  /** @brief The grid's lock. */
  mutex_t* getMutex()
  {
    return access_;
  }

protected:
  unsigned int size_x_;
  unsigned int size_y_;
  double resolution_;
  double origin_x_;
  double origin_y_;
  std::vector<unsigned char> costmap_;
  unsigned char default_value_;

private:
  mutex_t* access_;
};
}  // namespace costmap_2d

#endif  // COSTMAP_2D_COSTMAP_2D_H_
