#include <costmap_2d/costmap_2d.h>

#include <algorithm>
#include <cmath>

namespace costmap_2d
{
Costmap2D::Costmap2D(unsigned int cells_size_x, unsigned int cells_size_y, double resolution, double origin_x,
                     double origin_y, unsigned char default_value)
  : size_x_(cells_size_x)
  , size_y_(cells_size_y)
  , resolution_(resolution)
  , origin_x_(origin_x)
  , origin_y_(origin_y)
  , costmap_(static_cast<size_t>(cells_size_x) * cells_size_y, default_value)
  , default_value_(default_value)
  , access_(new mutex_t())
{
}

Costmap2D::Costmap2D()
  : size_x_(0), size_y_(0), resolution_(0.0), origin_x_(0.0), origin_y_(0.0), default_value_(0), access_(new mutex_t())
{
}

Costmap2D::Costmap2D(const Costmap2D& other)
  : size_x_(other.size_x_)
  , size_y_(other.size_y_)
  , resolution_(other.resolution_)
  , origin_x_(other.origin_x_)
  , origin_y_(other.origin_y_)
  , costmap_(other.costmap_)
  , default_value_(other.default_value_)
  , access_(new mutex_t())
{
}

Costmap2D& Costmap2D::operator=(const Costmap2D& other)
{
  if (this != &other)
  {
    size_x_ = other.size_x_;
    size_y_ = other.size_y_;
    resolution_ = other.resolution_;
    origin_x_ = other.origin_x_;
    origin_y_ = other.origin_y_;
    costmap_ = other.costmap_;
    default_value_ = other.default_value_;
  }
  return *this;
}

Costmap2D::~Costmap2D()
{
  delete access_;
}

unsigned char Costmap2D::getCost(unsigned int mx, unsigned int my) const
{
  return costmap_[getIndex(mx, my)];
}

unsigned char Costmap2D::getCost(unsigned int index) const
{
  return costmap_[index];
}

void Costmap2D::setCost(unsigned int mx, unsigned int my, unsigned char cost)
{
  costmap_[getIndex(mx, my)] = cost;
}

void Costmap2D::mapToWorld(unsigned int mx, unsigned int my, double& wx, double& wy) const
{
  wx = origin_x_ + (mx + 0.5) * resolution_;
  wy = origin_y_ + (my + 0.5) * resolution_;
}

bool Costmap2D::worldToMap(double wx, double wy, unsigned int& mx, unsigned int& my) const
{
  if (wx < origin_x_ || wy < origin_y_)
    return false;
  mx = static_cast<unsigned int>((wx - origin_x_) / resolution_);
  my = static_cast<unsigned int>((wy - origin_y_) / resolution_);
  return mx < size_x_ && my < size_y_;
}

void Costmap2D::worldToMapNoBounds(double wx, double wy, int& mx, int& my) const
{
  mx = static_cast<int>((wx - origin_x_) / resolution_);
  my = static_cast<int>((wy - origin_y_) / resolution_);
}

void Costmap2D::worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const
{
  const auto clamp_axis = [this](double w, double origin, unsigned int size) {
    if (w < origin)
      return 0;
    const double cells = (w - origin) / resolution_;
    if (cells >= static_cast<double>(size))
      return static_cast<int>(size) - 1;
    return static_cast<int>(cells);
  };
  mx = clamp_axis(wx, origin_x_, size_x_);
  my = clamp_axis(wy, origin_y_, size_y_);
}

unsigned char* Costmap2D::getCharMap() const
{
  return const_cast<unsigned char*>(costmap_.data());
}

unsigned int Costmap2D::getSizeInCellsX() const
{
  return size_x_;
}

unsigned int Costmap2D::getSizeInCellsY() const
{
  return size_y_;
}

double Costmap2D::getSizeInMetersX() const
{
  return (size_x_ - 1 + 0.5) * resolution_;
}

double Costmap2D::getSizeInMetersY() const
{
  return (size_y_ - 1 + 0.5) * resolution_;
}

double Costmap2D::getOriginX() const
{
  return origin_x_;
}

double Costmap2D::getOriginY() const
{
  return origin_y_;
}

double Costmap2D::getResolution() const
{
  return resolution_;
}

unsigned int Costmap2D::cellDistance(double world_dist)
{
  const double cells = std::max(0.0, std::ceil(world_dist / resolution_));
  return static_cast<unsigned int>(cells);
}

void Costmap2D::resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x,
                          double origin_y)
{
  size_x_ = size_x;
  size_y_ = size_y;
  resolution_ = resolution;
  origin_x_ = origin_x;
  origin_y_ = origin_y;
  costmap_.assign(static_cast<size_t>(size_x) * size_y, default_value_);
}

void Costmap2D::resetMap(unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn)
{
  xn = std::min(xn, size_x_);
  yn = std::min(yn, size_y_);
  for (unsigned int y = y0; y < yn; ++y)
    std::fill(costmap_.begin() + getIndex(x0, y), costmap_.begin() + getIndex(x0, y) + (xn > x0 ? xn - x0 : 0),
              default_value_);
}

void Costmap2D::updateOrigin(double new_origin_x, double new_origin_y)
{
  const int shift_x = static_cast<int>(std::floor((new_origin_x - origin_x_) / resolution_));
  const int shift_y = static_cast<int>(std::floor((new_origin_y - origin_y_) / resolution_));
  if (shift_x == 0 && shift_y == 0)
    return;
  std::vector<unsigned char> moved(costmap_.size(), default_value_);
  for (int y = 0; y < static_cast<int>(size_y_); ++y)
  {
    const int old_y = y + shift_y;
    if (old_y < 0 || old_y >= static_cast<int>(size_y_))
      continue;
    for (int x = 0; x < static_cast<int>(size_x_); ++x)
    {
      const int old_x = x + shift_x;
      if (old_x < 0 || old_x >= static_cast<int>(size_x_))
        continue;
      moved[getIndex(x, y)] = costmap_[getIndex(old_x, old_y)];
    }
  }
  costmap_.swap(moved);
  origin_x_ += shift_x * resolution_;
  origin_y_ += shift_y * resolution_;
}
}  // namespace costmap_2d
