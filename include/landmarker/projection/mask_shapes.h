#pragma once
// 2D shapes from projected points, rasterised by pixel centres (pixel (x, y) is inside when its
// centre (x, y) is, the sampling a ray-traced ground truth uses), so hull masks keep sub-pixel
// accuracy instead of rounding every point to a pixel:
//   - the convex hull (Andrew's monotone chain) and its rasterisation;
//   - a concave "slab hull": the points are cut into horizontal slabs `gap` px high (each
//     overlapping the next by half), each slab's points are split where two neighbours along
//     the row are more than `gap` apart, and the union of the convex hulls of the pieces is the
//     shape. Exact on convex outlines, it follows a tree's trunk under its crown or a lamp
//     post's arm, and bridges the sampling gaps of a LiDAR (gap = a few point spacings);
//   - morphological closing and hole filling of binary masks.
// Coordinates are relative to the mask's own top-left pixel.

#include "landmarker/export/mask.h"

#include <Eigen/Core>

#include <vector>

namespace landmarker {

/// Convex hull, counter-clockwise in image coordinates (y down), without collinear points.
/// Fewer than 3 distinct points give those points.
std::vector<Eigen::Vector2f> ConvexHull(std::vector<Eigen::Vector2f> points);

/// The convex hull of axis-aligned squares centred at `points` with the given half sides
/// (the hull of the centres grown by each hull vertex's square).
std::vector<Eigen::Vector2f> ConvexHullOfSquares(const std::vector<Eigen::Vector2f>& points,
                                                 const std::vector<float>& half_sides);

/// Pixels x0..x1 (both included) of row y.
struct PixelSpan {
  int y, x0, x1;
};

/// The row spans of the pixels whose centres lie inside (or on) the convex polygon (any
/// orientation), clipped to width x height.
std::vector<PixelSpan> ConvexPolygonSpans(const std::vector<Eigen::Vector2f>& polygon, int width,
                                          int height);

/// Pixels whose centres lie inside (or on) the convex polygon, in a mask of the given size.
BinaryMask RasterizeConvexPolygon(const std::vector<Eigen::Vector2f>& polygon, int width, int height);

/// The mask of the convex hull of the points' squares (as ConvexHullOfSquares, computed on the
/// extreme points of quarter-pixel columns, so its cost grows with the points' extent, not
/// their number).
BinaryMask ConvexHullMask(const std::vector<Eigen::Vector2f>& points,
                          const std::vector<float>& half_sides, int width, int height);

/// The slab hull of `points` with maximal bridged gap `gap` [px] (see the header comment); each
/// piece's hull is grown by the points' squares as in ConvexHullOfSquares.
BinaryMask SlabHull(const std::vector<Eigen::Vector2f>& points, const std::vector<float>& half_sides,
                    float gap, int width, int height);

/// The typical vertical gap between the rows of a LiDAR landmark's projected points [px]: in
/// columns one pixel wide, the gaps between vertically consecutive points (of at least one
/// pixel), and of those each of the `quantiles` (one sort of the gaps). Scan lines are a fixed
/// angle apart, so they project a few pixels apart whatever the distance, more than the point
/// spacing along a line that sets the other kernels. 0 when there are no such gaps.
std::vector<float> VerticalRowGaps(const std::vector<Eigen::Vector2f>& points,
                                   const std::vector<float>& quantiles);

/// Vertical closing: in every column, unset runs of at most `max_gap` px between two set pixels
/// are set. Bridges the gaps between scan lines without widening the mask. Runs longer than
/// `edge_gap` are set only where every row of the run holds set pixels on both sides of it
/// (inside the outline, not at its edge); edge_gap >= max_gap closes them all.
BinaryMask CloseColumns(const BinaryMask& mask, int max_gap, int edge_gap);
inline BinaryMask CloseColumns(const BinaryMask& mask, int max_gap) {
  return CloseColumns(mask, max_gap, max_gap);
}

/// Raises every column's top: the `rows` px above its topmost set pixel are set (clipped to
/// the mask). Columns without a set pixel stay empty.
BinaryMask ExtendColumnTops(const BinaryMask& mask, int rows);

/// Morphological closing with a disc of diameter `kernel` px (odd; 1 = no change). Pixels near
/// the mask's own border behave as if the mask continued beyond it.
BinaryMask CloseMask(const BinaryMask& mask, int kernel);

/// Sets every pixel not 4-connected to the mask's border through unset pixels.
BinaryMask FillHoles(const BinaryMask& mask);

}  // namespace landmarker
