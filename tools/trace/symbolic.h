// Symbolic perturbation for exact motorcycle tracing.
//
// Every motorcycle trace k runs on its iso-line shifted by an infinitesimal
// eps_k to the LEFT of its direction (left is invariant under the quarter-turn
// transitions between charts). eps_0 >> eps_1 >> ... (a lower trace id is a
// larger infinitesimal). With that, a trace never passes exactly through a
// mesh vertex or along a mesh edge, two traces on the same iso-line never
// meet, and every decision is an exact comparison of dyadic doubles followed,
// on a tie, by a comparison of infinitesimal terms.
#pragma once
#include <climits>

namespace tmq::trace {

// value + sign * eps_{id}; sign == 0 means no infinitesimal part.
struct Sym {
  double value = 0;
  int id = INT_MAX;
  int sign = 0;
};

inline int sgn(double x) { return (x > 0) - (x < 0); }

// -1, 0, +1 as a < b, a == b, a > b.
inline int compare(const Sym& a, const Sym& b) {
  if (a.value != b.value) return a.value < b.value ? -1 : 1;
  const int ia = a.sign ? a.id : INT_MAX, ib = b.sign ? b.id : INT_MAX;
  if (ia == ib) return ia == INT_MAX ? 0 : sgn(a.sign - b.sign);
  return ia < ib ? sgn(a.sign) : -sgn(b.sign);
}
inline bool operator<(const Sym& a, const Sym& b) { return compare(a, b) < 0; }
inline bool operator>(const Sym& a, const Sym& b) { return compare(a, b) > 0; }

}  // namespace tmq::trace
