// How `lookout explain` writes numbers, vectors and matrices (text), shared by its sections.
#pragma once

#include <glm/glm.hpp>

#include <string>

namespace lookout::app {

// Row i of M as e_i^T M (GLM's row-vector product), so nothing reads GLM's column-major storage
// by hand.
glm::dvec4 rowOf(const glm::dmat4& M, int i);

// |v| without overflow or underflow in the sum of squares.
double norm(const glm::dvec3& v);

// %.6f, enough to recognise 1/sqrt(2) = 0.707107; a negative that rounds to zero prints as 0.
// Very large values switch to %.9g rather than print hundreds of digits.
std::string fixed(double v);
// (x, y, z) of fixed() values.
std::string vec(const glm::dvec3& v);
// Inputs as the user typed them: (-1, 0, 1).
std::string brief(const glm::dvec3& v);
// %.3g: errors and tolerances.
std::string small(double v);

// "NAME =" and the four rows, indented.
void printMatrix(const std::string& name, const glm::dmat4& M, int indent = 3);

// The rotation check's tolerance in explain (checkRotation's default).
inline constexpr double kCheckTolerance = 1e-9;

// The camera after a move: the eye, T (translates by -eye), Tr = R T and the rotation check on R,
// in one line.
void printCameraState(const glm::dmat4& R, const glm::dvec3& eye, int indent);

}  // namespace lookout::app
