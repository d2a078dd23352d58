#pragma once
// Small geometry helpers shared by fitting and binding: points from float arrays, normals,
// boundary vertices, connected components and the edge list of a triangle mesh.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace parley::character {

std::vector<Eigen::Vector3d> toPoints(const std::vector<float>& positions);
std::vector<float> toFloats(const std::vector<Eigen::Vector3d>& points);
// Area-weighted vertex normals (unit; zero for isolated vertices).
std::vector<Eigen::Vector3d> vertexNormals(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<std::uint32_t>& triangles);
Eigen::Vector3d triangleNormal(const std::vector<Eigen::Vector3d>& points, const std::vector<std::uint32_t>& triangles,
                               std::uint32_t t);
// Vertices on an edge used by exactly one triangle (the rim of an open surface).
std::vector<bool> boundaryVertices(std::size_t vertexCount, const std::vector<std::uint32_t>& triangles);
// Per vertex, the index of its connected component (by shared triangles); components are numbered
// by decreasing size. Vertices in no triangle get their own component.
std::vector<std::uint32_t> connectedComponents(std::size_t vertexCount, const std::vector<std::uint32_t>& triangles,
                                               std::size_t* componentCount = nullptr);
// Unique undirected edges (a < b).
std::vector<std::pair<std::uint32_t, std::uint32_t>> uniqueEdges(const std::vector<std::uint32_t>& triangles);
// The diagonal of the axis-aligned bounding box of the given vertices (all when empty).
double boundingDiagonal(const std::vector<Eigen::Vector3d>& points, const std::vector<std::uint32_t>& subset = {});

}  // namespace parley::character
