#include "studies/paper/published.hpp"

#include <cstdio>

namespace scout::paper {

double paperPublishedS(int side) {
  for (const PaperMapSizePoint& p : kPaperMapSizes) {
    if (p.side == side) return p.s_h3_h4;
  }
  return kNoValue;
}

std::string weightLabel(double alpha, double beta) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g:%g", alpha, beta);
  return buffer;
}

}  // namespace scout::paper
