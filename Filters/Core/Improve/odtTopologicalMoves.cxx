// SPDX-License-Identifier: BSD-3-Clause
#include "odtTopologicalMoves.h"

#include "odtCavity.h"

#include <algorithm>
#include <limits>
#include <map>

namespace odt
{
namespace
{

/// Above every quality: the value of an empty sub-polygon.
constexpr double Unbounded = 2.0;

std::array<int, 3> Sorted(int a, int b, int c)
{
  std::array<int, 3> s = { a, b, c };
  std::sort(s.begin(), s.end());
  return s;
}

} // namespace

bool OrderRing(const std::vector<Tetrahedron>& tets, int a, int b, std::vector<int>& ring, std::vector<int>& tetOrder)
{
  ring.clear();
  tetOrder.clear();
  // Each tetrahedron gives the ring step p → q, where (a, b, p, q) is an
  // even permutation of its vertices (the same orientation).
  const size_t m = tets.size();
  std::vector<std::pair<int, int>> steps(m);
  for (size_t i = 0; i < m; ++i)
  {
    const Tetrahedron& T = tets[i];
    const int sa = SlotOf(T, a), sb = SlotOf(T, b);
    if (sa < 0 || sb < 0)
    {
      return false;
    }
    int others[2], n = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != sa && k != sb)
      {
        others[n++] = k;
      }
    }
    const int slots[4] = { sa, sb, others[0], others[1] };
    int inversions = 0;
    for (int x = 0; x < 4; ++x)
    {
      for (int y = x + 1; y < 4; ++y)
      {
        inversions += slots[x] > slots[y];
      }
    }
    steps[i] = inversions % 2 == 0 ? std::make_pair(T[others[0]], T[others[1]])
                                   : std::make_pair(T[others[1]], T[others[0]]);
  }
  if (m < 3)
  {
    return false;
  }
  // Follow the steps from the first; a closed ring uses each once.
  std::vector<char> used(m, 0);
  used[0] = 1;
  ring.push_back(steps[0].first);
  tetOrder.push_back(0);
  int current = steps[0].second;
  while (ring.size() < m)
  {
    size_t next = m;
    for (size_t i = 0; i < m; ++i)
    {
      if (!used[i] && steps[i].first == current)
      {
        next = i;
        break;
      }
    }
    if (next == m)
    {
      return false;
    }
    used[next] = 1;
    ring.push_back(current);
    tetOrder.push_back(static_cast<int>(next));
    current = steps[next].second;
  }
  return current == ring.front();
}

CavityReplacement BestEdgeRemoval(const std::vector<Vec3>& points, int a, int b, const std::vector<int>& ring,
  const QualityMeasure& measure)
{
  CavityReplacement result;
  const int m = static_cast<int>(ring.size());
  if (m < 3 || m > MaxEdgeRemovalRing)
  {
    return result;
  }
  // Quality of the two tetrahedra of the ring triangle (i, j, k), i < j < k.
  // The ring turns clockwise seen from a (that is what the orientation of
  // (a, b, ring[i], ring[i + 1]) means), so (r_i, r_j, r_k, b) and
  // (r_k, r_j, r_i, a) are the positive orders.
  std::vector<double> triangle(m * m * m, std::numeric_limits<double>::quiet_NaN());
  const auto pair = [&](int i, int j, int k) {
    double& q = triangle[(i * m + j) * m + k];
    if (q != q)
    {
      const Vec3 &pi = points[ring[i]], &pj = points[ring[j]], &pk = points[ring[k]];
      q = std::min(measure(pi, pj, pk, points[b]), measure(pk, pj, pi, points[a]));
    }
    return q;
  };
  // Klincsek: best[i][k] = the best worst quality over the triangulations of
  // the sub-polygon ring[i..k] (closed by the chord ik), choice[i][k] its apex.
  std::vector<double> best(m * m, Unbounded);
  std::vector<int> choice(m * m, -1);
  for (int length = 2; length < m; ++length)
  {
    for (int i = 0; i + length < m; ++i)
    {
      const int k = i + length;
      double value = -Unbounded;
      for (int j = i + 1; j < k; ++j)
      {
        const double v = std::min({ best[i * m + j], best[j * m + k], pair(i, j, k) });
        if (v > value)
        {
          value = v;
          choice[i * m + k] = j;
        }
      }
      best[i * m + k] = value;
    }
  }
  std::vector<std::pair<int, int>> stack = { { 0, m - 1 } };
  while (!stack.empty())
  {
    const auto [i, k] = stack.back();
    stack.pop_back();
    if (k - i < 2)
    {
      continue;
    }
    const int j = choice[i * m + k];
    result.added.push_back({ ring[i], ring[j], ring[k], b });
    result.added.push_back({ ring[k], ring[j], ring[i], a });
    stack.push_back({ i, j });
    stack.push_back({ j, k });
  }
  for (int i = 0; i < m; ++i)
  {
    result.removed.push_back({ a, b, ring[i], ring[(i + 1) % m] });
  }
  result.worst = best[m - 1];
  result.found = true;
  return result;
}

CavityReplacement BestMultiFaceRemoval(const std::vector<Vec3>& points, int a, int b,
  const std::array<int, 3>& face, const std::vector<Tetrahedron>& starA, const std::vector<Tetrahedron>& starB,
  const QualityMeasure& measure)
{
  CavityReplacement result;
  // The faces of the links of a and b, keyed by their sorted vertices, with
  // the tetrahedron each comes from.
  std::map<std::array<int, 3>, Tetrahedron> linkA, linkB;
  const auto collect = [](const std::vector<Tetrahedron>& star, int apex,
                         std::map<std::array<int, 3>, Tetrahedron>& link) {
    for (const Tetrahedron& t : star)
    {
      const int slot = SlotOf(t, apex);
      if (slot >= 0)
      {
        const auto& f = OppositeFaces[slot];
        link.emplace(Sorted(t[f[0]], t[f[1]], t[f[2]]), t);
      }
    }
  };
  collect(starA, a, linkA);
  collect(starB, b, linkB);
  const auto sandwiched = [&](const std::array<int, 3>& f) { return linkA.count(f) && linkB.count(f); };
  const std::array<int, 3> root = Sorted(face[0], face[1], face[2]);
  if (!sandwiched(root))
  {
    return result;
  }
  // The face across the edge (p, q) of the sandwiched face g within the
  // link of a: the third vertex x of the other tetrahedron of a on the
  // triangle (a, p, q).
  const auto across = [&](const std::array<int, 3>& g, int p, int q, std::array<int, 3>& next) {
    const Tetrahedron& ta = linkA.at(g);
    for (const Tetrahedron& t : starA)
    {
      if (t != ta && SlotOf(t, a) >= 0 && SlotOf(t, p) >= 0 && SlotOf(t, q) >= 0)
      {
        int x = -1;
        for (int v : t)
        {
          if (v != a && v != p && v != q)
          {
            x = v;
          }
        }
        next = Sorted(p, q, x);
        return sandwiched(next);
      }
    }
    return false;
  };
  // Tree of sandwiched faces grown from the root, breadth first.
  struct Node
  {
    std::array<int, 3> face;
    int child[3] = { -1, -1, -1 }; ///< across the edge opposite face[e]
    double stop[3] = { 0, 0, 0 };  ///< quality of the tetrahedron a b + that edge
    double value = 0.0;
  };
  std::vector<Node> tree;
  std::map<std::array<int, 3>, int> visited;
  tree.push_back(Node{ root });
  visited[root] = 0;
  for (size_t n = 0; n < tree.size(); ++n)
  {
    for (int e = 0; e < 3; ++e)
    {
      const std::array<int, 3> g = tree[n].face;
      const int r = g[e], p = g[(e + 1) % 3], q = g[(e + 2) % 3];
      const Tetrahedron& ta = linkA.at(g);
      tree[n].stop[e] = measure(points, WithVertex(ta, SlotOf(ta, r), b));
      std::array<int, 3> next;
      if (across(g, p, q, next) && !visited.count(next))
      {
        visited[next] = static_cast<int>(tree.size());
        tree[n].child[e] = static_cast<int>(tree.size());
        tree.push_back(Node{ next });
      }
    }
  }
  // Children come after their parents: evaluate in reverse.
  for (size_t n = tree.size(); n-- > 0;)
  {
    double value = Unbounded;
    for (int e = 0; e < 3; ++e)
    {
      const int c = tree[n].child[e];
      value = std::min(value, c < 0 ? tree[n].stop[e] : std::max(tree[n].stop[e], tree[c].value));
    }
    tree[n].value = value;
  }
  // The chosen faces: a child is taken when it beats stopping at its edge.
  std::vector<int> chosen = { 0 };
  for (size_t i = 0; i < chosen.size(); ++i)
  {
    const Node& node = tree[chosen[i]];
    for (int e = 0; e < 3; ++e)
    {
      const int c = node.child[e];
      if (c >= 0 && tree[c].value > node.stop[e])
      {
        chosen.push_back(c);
      }
    }
  }
  // The edges of the chosen faces that only one of them has bound the new
  // edge's ring (a set that closes around a vertex fails the caller's
  // validity check).
  std::map<std::pair<int, int>, int> edgeUse;
  for (int n : chosen)
  {
    const auto& g = tree[n].face;
    for (int e = 0; e < 3; ++e)
    {
      const int p = g[(e + 1) % 3], q = g[(e + 2) % 3];
      ++edgeUse[{ std::min(p, q), std::max(p, q) }];
    }
  }
  result.worst = Unbounded;
  for (int n : chosen)
  {
    const auto& g = tree[n].face;
    const Tetrahedron& ta = linkA.at(g);
    result.removed.push_back(ta);
    result.removed.push_back(linkB.at(g));
    for (int e = 0; e < 3; ++e)
    {
      const int r = g[e], p = g[(e + 1) % 3], q = g[(e + 2) % 3];
      if (edgeUse[{ std::min(p, q), std::max(p, q) }] == 1)
      {
        result.added.push_back(WithVertex(ta, SlotOf(ta, r), b));
        result.worst = std::min(result.worst, measure(points, result.added.back()));
      }
    }
  }
  result.found = true;
  return result;
}

} // namespace odt
