// Random test inputs that are the same whichever compiler built the test.
//
// C++ does not say in which order the arguments of a call are evaluated (they are
// indeterminately sequenced, [expr.call]), so glm::vec3(u(rng), u(rng), u(rng)) puts the first
// draw into x when clang builds it (left to right) and into z when g++ does (right to left): the
// "same" random scene was a different scene under the two compilers, and tolerances measured on
// one failed on the other. Braced lists ({u(rng), u(rng)}) and separate declarations are
// evaluated left to right by every compiler; a call with draws in more than one argument is not.
// random_vec<N> draws a vector's components in one fixed order — the last component first,
// which is the order g++ 12 evaluated those constructors in — so the scenes, and the tolerances
// observed on them, stay the ones the tests were written against. docs/conventions.md says more.
#pragma once

#include <glm/glm.hpp>

#include <random>

namespace rk::test {

// N values of draw(), the last component drawn first.
template <int N, class Draw>
auto random_vec(Draw&& draw) {
    glm::vec<N, decltype(draw())> v;
    for (int i = N - 1; i >= 0; --i) v[i] = draw();
    return v;
}

// N values of the distribution `dist`, the last component drawn first.
template <int N, class Dist>
auto random_vec(Dist& dist, std::mt19937& rng) {
    return random_vec<N>([&] { return dist(rng); });
}

}  // namespace rk::test
