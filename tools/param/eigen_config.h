// Included before any Eigen header by tmq-param's sources: Eigen's internal
// assertions cost a factor ~3 in the sparse factorizations and the build does
// not define NDEBUG. Input errors are checked by tmq itself, never by Eigen.
#pragma once
#ifndef EIGEN_NO_DEBUG
#define EIGEN_NO_DEBUG 1
#endif
