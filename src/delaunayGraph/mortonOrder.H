/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | delaunayGraphMotion
   \\    /   O peration     |
    \\  /    A nd           | Delaunay graph mapping for OpenFOAM
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of delaunayGraphMotion.

    delaunayGraphMotion is free software: you can redistribute it and/or
    modify it under the terms of the GNU General Public License as published
    by the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

Description
    The Morton (Z-order) sort of query points by which graph::locate walks:
    each walk then starts from the previous point's element, near it. A
    radix sort of 64-bit codes, plain C++ (internal to the core).

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraph_mortonOrder_H
#define delaunayGraph_mortonOrder_H

#include <algorithm>
#include <cstdint>
#include <cstddef>
#include <limits>
#include <vector>

namespace delaunayGraph
{
namespace
{

//- Spread the low bits of x (21 in 3D, 32 in 2D) to every Dim-th bit:
//  the Morton code's share of one coordinate
template<int Dim>
inline std::uint64_t spreadBits(std::uint64_t x)
{
    static constexpr int shift[2][5] = {{16, 8, 4, 2, 1}, {32, 16, 8, 4, 2}};
    static constexpr std::uint64_t mask[2][6] =
    {
        {
            0xffffffffull, 0x0000ffff0000ffffull, 0x00ff00ff00ff00ffull,
            0x0f0f0f0f0f0f0f0full, 0x3333333333333333ull,
            0x5555555555555555ull
        },
        {
            0x1fffffull, 0x1f00000000ffffull, 0x1f0000ff0000ffull,
            0x100f00f00f00f00full, 0x10c30c30c30c30c3ull,
            0x1249249249249249ull
        }
    };
    constexpr int d = Dim == 3;
    x &= mask[d][0];
    for (int k = 0; k < 5; ++k)
    {
        x = (x | x << shift[d][k]) & mask[d][k + 1];
    }
    return x;
}


//- The n points q (Dim coordinates each) in the order of a Morton
//  (Z-order) curve on their bounding box: the keys radix-sorted, 16 bits
//  a pass. CGAL's hilbert_sort (indirect nth_element) dominated a
//  locate of millions of points; the walks are as short
template<int Dim>
std::vector<std::uint32_t> mortonOrder(const double* q, const std::size_t n)
{
    constexpr int bits = Dim == 3 ? 21 : 32;
    const double maxQ = double((std::uint64_t(1) << bits) - 1);
    double lo[Dim], scale[Dim];
    for (int k = 0; k < Dim; ++k)
    {
        double a = std::numeric_limits<double>::max(), b = -a;
        for (std::size_t i = 0; i < n; ++i)
        {
            a = std::min(a, q[Dim*i + k]);
            b = std::max(b, q[Dim*i + k]);
        }
        lo[k] = a;
        scale[k] = b > a ? maxQ/(b - a) : 0;
    }

    std::vector<std::uint64_t> key(n), keyTmp(n);
    std::vector<std::uint32_t> order(n), orderTmp(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        std::uint64_t code = 0;
        for (int k = 0; k < Dim; ++k)
        {
            double c = (q[Dim*i + k] - lo[k])*scale[k];
            c = c >= 0 ? std::min(c, maxQ) : 0;     // NaN too
            const std::uint64_t u = std::uint64_t(c);
            code |= spreadBits<Dim>(u) << k;
        }
        key[i] = code;
        order[i] = std::uint32_t(i);
    }

    std::vector<std::size_t> count(1 << 16);
    for (int shift = 0; shift < 64; shift += 16)
    {
        std::fill(count.begin(), count.end(), 0);
        for (std::size_t i = 0; i < n; ++i)
        {
            ++count[(key[i] >> shift) & 0xffff];
        }
        if (n && count[(key[0] >> shift) & 0xffff] == n)
        {
            continue;   // one digit: the pass changes nothing
        }
        std::size_t sum = 0;
        for (std::size_t& c : count)
        {
            const std::size_t ci = c;
            c = sum;
            sum += ci;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::size_t d = count[(key[i] >> shift) & 0xffff]++;
            keyTmp[d] = key[i];
            orderTmp[d] = order[i];
        }
        key.swap(keyTmp);
        order.swap(orderTmp);
    }
    return order;
}

} // End anonymous namespace
} // End namespace delaunayGraph

#endif

// ************************************************************************* //
