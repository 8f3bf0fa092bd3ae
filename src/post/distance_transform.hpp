// The exact Euclidean distance transform of a grid of cells: for every
// cell, the distance (in cells, between centres) to the nearest cell of a
// set. Felzenszwalb & Huttenlocher (2012), "Distance transforms of sampled
// functions", Theory of Computing 8, 415-428: the lower envelope of
// parabolas along each row, then along each column of the result, O(cells).
#pragma once

#include <vector>

namespace damsph {

/// Squared distances, in cells, from each cell of an nx x ny grid (row by
/// row, as post/raster.hpp stores them) to the nearest cell whose `in_set`
/// is non-zero; +infinity everywhere when the set is empty.
std::vector<double> squared_distance_to_set(const std::vector<char>& in_set, int nx, int ny);

}  // namespace damsph
