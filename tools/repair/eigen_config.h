// Included before any Eigen header by tmq-repair's sources (as tmq-param's
// tools/param/eigen_config.h): Eigen's internal assertions off; input errors
// are checked by tmq itself.
#pragma once
#ifndef EIGEN_NO_DEBUG
#define EIGEN_NO_DEBUG 1
#endif
