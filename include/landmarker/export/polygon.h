#pragma once
// Masks as COCO polygons that decode back to exactly the same pixels. Boundaries are traced along
// pixel edges (vertices on pixel corners, in COCO's convention where pixel (x, y) covers
// [x, x+1) x [y, y+1)), collinear vertices are dropped, and holes are joined to their outer
// boundary by out-and-back bridges, which cancel under the even-odd rule pycocotools uses to
// rasterise polygons. One polygon per connected component (8-connected).

#include "landmarker/export/mask.h"

#include <vector>

namespace landmarker {

/// Flat [x1, y1, x2, y2, ...] lists, each with >= 3 vertices (pycocotools reads 4 numbers as a box).
using Polygons = std::vector<std::vector<double>>;

/// Largest |coordinate| (px) a polygon may have; far beyond any image, small enough that the
/// rasteriser's arithmetic stays exact and finite.
inline constexpr double kMaxPolygonCoordinate = 1e7;

/// True when every value is finite and within kMaxPolygonCoordinate.
bool AllWithinPolygonRange(const std::vector<double>& flat);

Polygons MaskToPolygons(const BinaryMask& mask);
/// Rasterises polygons (even-odd per polygon, union over polygons) by pixel centres, as
/// pycocotools does; the inverse of MaskToPolygons. Parts outside the image are cut off; a polygon
/// with a coordinate that fails AllWithinPolygonRange is skipped (readers reject those first).
BinaryMask PolygonsToMask(const Polygons& polygons, int width, int height);

}  // namespace landmarker
