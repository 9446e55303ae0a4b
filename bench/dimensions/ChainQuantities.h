//===- ChainQuantities.h - The kernel on quantities -------------*- C++ -*-===//
#ifndef OCE_BENCH_CHAINQUANTITIES_H
#define OCE_BENCH_CHAINQUANTITIES_H

#include "Chain.h"

#include <oce/stdlib/quantities.h>

/// runChainDouble on oce::Length and oce::Velocity.
void runChainQuantities(std::vector<oce::Length> &X,
                        std::vector<oce::Velocity> &V, const ChainParameters &P,
                        int Steps);

#endif // OCE_BENCH_CHAINQUANTITIES_H
