#pragma once

#include <vector>

#include "sim/box_decomposition.h"

namespace placegrasp {

/// MuJoCo 2.2 prunes collisions between bodies (sweep and prune over body boxes) but then tests
/// every geom of one body against every geom of the other, and the world body's geoms against
/// every body. An object of 700 box pieces against a rack of 2,000 would cost 1.4 million
/// geom-pair tests a step. So the pieces of a mesh are split into spatial clusters, each its own
/// body (welded to the object's free body, or static for the environment), and the body-level
/// pruning drops all but the clusters that are near each other.
///
/// The clusters are the leaves of a median split of the piece centres along their longest
/// extent, down to at most `max_pieces` pieces a leaf: every piece is in exactly one cluster,
/// and the clusters are deterministic (ties keep the pieces' order).
std::vector<std::vector<int>> ClusterPieces(const std::vector<BoxPiece>& pieces, int max_pieces);

/// About √n pieces a cluster (at least 16): as many clusters as pieces in each, which balances
/// the pruning of cluster pairs against the piece pairs within a cluster pair.
int BalancedClusterSize(size_t pieces);

}  // namespace placegrasp
