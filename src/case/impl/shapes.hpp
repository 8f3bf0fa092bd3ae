// The drawing primitives of the geometry script on the lattice: boxes (solid
// or faces), flood fill of a void region, cylinders, points, polylines,
// spheres. Each applies command.transform to the shape's coordinates:
//  - aligned (move, scale, or none): a box's transformed corners, then the
//    nearest-node rule; a negative scale swaps the faces it mirrors;
//  - rotated: a box (drawbox, fillbox) is the nodes that the inverse
//    transform takes into the box, within 1e-6 dp; its faces are those nodes
//    with a 6-neighbour (4 in 2D) outside the box beyond that face's plane
//    (damsph's rule; GenCase's is not known);
//  - points, polyline vertices, the fillbox seed, cylinder axis ends and the
//    sphere centre are transformed; radii are kept as written (a scale does
//    not change them: inferred, unverified against GenCase).
#pragma once

#include <cstddef>
#include <set>

#include "case/case_spec.hpp"
#include "case/impl/lattice.hpp"

namespace damsph::case_impl {

struct DrawResult {
  std::size_t nodes = 0;    // nodes written (or erased)
  bool clipped = false;     // part of the shape lay outside the definition
  std::size_t outside = 0;  // of those, the nodes the shape has there (0: not counted)
};

/// <drawbox>: the nodes nearest to the box's bounds on each axis and all
/// between (solid in full mode), or the planes of those nodes for the listed
/// faces. A solid box in GenCase's default or solid draw mode (3D) is drawn
/// as solid_box.hpp says: the inner nodes of that node box and a few columns
/// of its vertical faces. In 2D y is the plane, and front/back are ignored.
DrawResult draw_box(Lattice& lattice, const Pen& pen, const GeometryCommand& command);

/// <fillbox>, <fillpoint>: flood fill (6-connected, 4 in 2D) from the node
/// nearest to the seed through the nodes of the box (fillpoint: of the whole
/// definition) that hold what <modefill> names (void: empty, fluid, bound);
/// all of them are painted, and with "border" also the nodes of the box next
/// to them that the fill could not grow into. Throws CaseError if the seed is
/// outside the box or on a node the modefill does not fill.
DrawResult fill_box(Lattice& lattice, const Pen& pen, const GeometryCommand& command);

/// <drawcylinder>: the axis ends go to their nearest nodes (GenCase's rule:
/// its 140 random cylinders have the lattice-point counts of discs centred
/// on a node, N(r) = 1, 5, 9, 13, 21, ...); solid/full: the nodes within
/// radius of that axis segment (within 1e-6 dp), ends included; face/wire:
/// those of them with a neighbour outside.
DrawResult draw_cylinder(Lattice& lattice, const Pen& pen, const GeometryCommand& command);

/// <drawpoint>, <drawpoints>: the node nearest to each point (the draw mode
/// does not matter).
DrawResult draw_points(Lattice& lattice, const Pen& pen, const GeometryCommand& command);

/// <drawline>: each segment of the polyline is sampled at n + 1 evenly spaced
/// points, n = ceil(length / (dp / 4)) (ends included), and the nearest node
/// of each sample is drawn, each node once. A diagonal gives the diagonal
/// nodes; a shallow slope gives both nodes where it crosses between rows.
DrawResult draw_line(Lattice& lattice, const Pen& pen, const GeometryCommand& command);

/// The nodes of one segment as <drawline> draws it (added to nodes); a
/// segment longer than 2.5e7 dp is a CaseError at where.
void segment_nodes(const Lattice& lattice, const Point3& a, const Point3& b,
                   const SourceLocation& where, std::set<Index3>& nodes);

/// Paints each node once (those off the lattice make the result clipped).
DrawResult paint_nodes(Lattice& lattice, const Pen& pen, const std::set<Index3>& nodes);

/// <drawsphere>: solid/full: the nodes within radius of the centre (within
/// 1e-9 dp); face/wire: those of them with a 6-neighbour (4 in 2D) outside.
/// In 2D the centre is moved along y onto the plane (a disc of that radius).
DrawResult draw_sphere(Lattice& lattice, const Pen& pen, const GeometryCommand& command);

}  // namespace damsph::case_impl
