// An orthographic camera that frames a set of 3D points in an image of a given
// size: the view direction (from the model towards the eye) and an up vector
// choose the orientation; the scale and centre are chosen so that every point
// lands inside the image with a margin. Used by the renderer (raster.h).
#pragma once
#include <string>
#include <vector>

#include "formats/geometry.h"

namespace tmq {

struct ViewOptions {
  int width = 1200, height = 900;   // pixels of the final image
  Vec3 view{0.55, 0.45, 1.0};       // from the model's centre towards the eye (any length)
  Vec3 up{0, 1, 0};                 // screen up (projected; replaced if parallel to view)
  double margin = 0.05;             // fraction of the smaller image side left free
  bool auto_view = false;           // true: replace `view` by auto_view_direction() of the model
};

// A view direction that shows the model broadside: mostly along its thinnest
// principal axis (of the points' covariance), tilted a little towards the other
// two; each axis is signed to face the default view (0.55, 0.45, 1).
Vec3 auto_view_direction(const std::vector<Vec3>& points);

// "X,Y,Z" -> vector; throws UsageError (for --view / --up) if not three finite
// numbers or all zero.
Vec3 parse_vector3(const std::string& text, const std::string& option);

// Azimuth (around the up axis y, degrees, 0 = looking from +z) and elevation
// (degrees above the x-z plane) -> a view direction.
Vec3 view_from_angles(double azimuth_deg, double elevation_deg);

struct Camera {
  Vec3 centre;                  // model point at the image centre
  Vec3 right, up, back;         // orthonormal: screen x, screen y, towards the eye
  double scale = 1;             // pixels per model unit
  double cx = 0, cy = 0;        // image centre in pixels
  double depth_extent = 1;      // range of depths of the framed points (model units)
  double diagonal = 1;          // bounding-box diagonal of the framed points

  // Screen position: x to the right, y downwards (pixel centres at +0.5),
  // z = depth towards the eye (larger is closer), in model units.
  Vec3 project(Vec3 p) const;
};

// Frames `points` (at least one) for an image of `opt.width` x `opt.height`
// pixels times `supersample`. Throws UsageError for a zero view vector.
Camera frame_points(const std::vector<Vec3>& points, const ViewOptions& opt, int supersample = 1);

}  // namespace tmq
