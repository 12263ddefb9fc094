// SPDX-License-Identifier: BSD-3-Clause
#include "odtVertexInsertion.h"

#include "odtCavity.h"
#include "odtPredicates.h"

#include <algorithm>
#include <map>

namespace odt
{
namespace
{

constexpr double Unbounded = 2.0;

/// Worst quality of tetrahedra (local indices).
double Worst(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets, const QualityMeasure& measure)
{
  double worst = Unbounded;
  for (const Tetrahedron& t : tets)
  {
    worst = std::min(worst, measure(points, t));
  }
  return worst;
}

/// The new tetrahedra of a cavity: p joined to each face of the chosen set
/// not shared by two of its tetrahedra.
std::vector<Tetrahedron> CavityTets(const std::vector<Tetrahedron>& tets,
  const std::vector<std::array<int, 4>>& neighbour, const std::vector<char>& inside, const std::vector<int>& chosen,
  int p)
{
  std::vector<Tetrahedron> added;
  for (int t : chosen)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int next = neighbour[t][k];
      if (next < 0 || !inside[next])
      {
        added.push_back(WithVertex(tets[t], k, p));
      }
    }
  }
  return added;
}

/// The cavity of a vertex at local index p by the tree programme (the
/// tetrahedra of `tets`, indices).
std::vector<int> TreeCavity(const LocalCavity& cavity, const std::vector<std::array<int, 4>>& neighbour, int start,
  int p, const QualityMeasure& measure)
{
  const std::vector<Tetrahedron>& tets = cavity.tets;
  struct Node
  {
    int tet;
    int child[4] = { -1, -1, -1, -1 };
    double stop[4] = { Unbounded, Unbounded, Unbounded, Unbounded };
    int parentSlot = -1; ///< the slot of the face towards the parent
    double value = 0.0;
  };
  std::vector<Node> tree;
  std::vector<int> visited(tets.size(), -1);
  tree.push_back(Node{ start });
  visited[start] = 0;
  for (size_t n = 0; n < tree.size(); ++n)
  {
    const int t = tree[n].tet;
    for (int k = 0; k < 4; ++k)
    {
      if (k == tree[n].parentSlot)
      {
        continue;
      }
      tree[n].stop[k] = measure(cavity.points, WithVertex(tets[t], k, p));
      const int next = neighbour[t][k];
      if (next >= 0 && visited[next] < 0)
      {
        visited[next] = static_cast<int>(tree.size());
        tree[n].child[k] = static_cast<int>(tree.size());
        Node child{ next };
        // The shared face, seen from the child: the slot of the vertex of
        // the child that is not in the parent.
        for (int s = 0; s < 4; ++s)
        {
          if (SlotOf(tets[t], tets[next][s]) < 0)
          {
            child.parentSlot = s;
          }
        }
        tree.push_back(child);
      }
    }
  }
  for (size_t n = tree.size(); n-- > 0;)
  {
    double value = Unbounded;
    for (int k = 0; k < 4; ++k)
    {
      if (k == tree[n].parentSlot)
      {
        continue;
      }
      const int c = tree[n].child[k];
      value = std::min(value, c < 0 ? tree[n].stop[k] : std::max(tree[n].stop[k], tree[c].value));
    }
    tree[n].value = value;
  }
  std::vector<int> nodes = { 0 };
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    const Node& node = tree[nodes[i]];
    for (int k = 0; k < 4; ++k)
    {
      const int c = node.child[k];
      if (c >= 0 && tree[c].value > node.stop[k])
      {
        nodes.push_back(c);
      }
    }
  }
  std::vector<int> chosen;
  for (int n : nodes)
  {
    chosen.push_back(tree[n].tet);
  }
  return chosen;
}

/// The connected set of tetrahedra around `start` whose circumspheres hold
/// p strictly (the Bowyer-Watson cavity; it always contains `start` so that
/// the result is not empty).
std::vector<int> DelaunayCavity(
  const LocalCavity& cavity, const std::vector<std::array<int, 4>>& neighbour, int start, int p)
{
  const std::vector<Vec3>& x = cavity.points;
  std::vector<char> seen(cavity.tets.size(), 0);
  std::vector<int> chosen = { start };
  seen[start] = 1;
  for (size_t i = 0; i < chosen.size(); ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int n = neighbour[chosen[i]][k];
      if (n >= 0 && !seen[n])
      {
        seen[n] = 1;
        const Tetrahedron& t = cavity.tets[n];
        if (InTetCircumsphere(x[t[0]], x[t[1]], x[t[2]], x[t[3]], x[p]) > 0)
        {
          chosen.push_back(n);
        }
      }
    }
  }
  return chosen;
}

/// Grows a cavity greedily: while the neighbour behind the worst new
/// tetrahedron's face is in the neighbourhood and taking it raises the
/// worst quality, take it. Unlike the tree programme this sees faces shared
/// by two tetrahedra of the set through different paths.
std::vector<int> GrowCavity(const LocalCavity& cavity, const std::vector<std::array<int, 4>>& neighbour,
  std::vector<int> chosen, int p, const QualityMeasure& measure)
{
  const std::vector<Tetrahedron>& tets = cavity.tets;
  std::vector<char> inside(tets.size(), 0);
  for (int t : chosen)
  {
    inside[t] = 1;
  }
  for (size_t step = 0; step < tets.size(); ++step)
  {
    double worst = Unbounded;
    int worstNeighbour = -1;
    for (int t : chosen)
    {
      for (int k = 0; k < 4; ++k)
      {
        const int n = neighbour[t][k];
        if (n >= 0 && inside[n])
        {
          continue;
        }
        const double q = measure(cavity.points, WithVertex(tets[t], k, p));
        if (q < worst)
        {
          worst = q;
          worstNeighbour = n;
        }
      }
    }
    if (worstNeighbour < 0)
    {
      break; // the worst face is on the boundary of the neighbourhood
    }
    inside[worstNeighbour] = 1;
    chosen.push_back(worstNeighbour);
    if (!(Worst(cavity.points, CavityTets(tets, neighbour, inside, chosen, p), measure) > worst))
    {
      chosen.pop_back();
      inside[worstNeighbour] = 0;
      break;
    }
  }
  return chosen;
}

/// The best of the tree programme's cavity, the Delaunay cavity and their
/// greedy growths, for a vertex at local index p.
void ChooseCavity(const LocalCavity& cavity, const std::vector<std::array<int, 4>>& neighbour, int start, int p,
  const QualityMeasure& measure, std::vector<int>& chosen, std::vector<Tetrahedron>& added)
{
  const std::vector<int> tree = TreeCavity(cavity, neighbour, start, p, measure);
  const std::vector<int> delaunay = DelaunayCavity(cavity, neighbour, start, p);
  const std::vector<int> candidates[4] = { tree, delaunay, GrowCavity(cavity, neighbour, tree, p, measure),
    GrowCavity(cavity, neighbour, delaunay, p, measure) };
  double best = -Unbounded;
  for (const std::vector<int>& c : candidates)
  {
    std::vector<char> inside(cavity.tets.size(), 0);
    for (int t : c)
    {
      inside[t] = 1;
    }
    std::vector<Tetrahedron> tets = CavityTets(cavity.tets, neighbour, inside, c, p);
    const double worst = Worst(cavity.points, tets, measure);
    if (worst > best)
    {
      best = worst;
      chosen = c;
      added = std::move(tets);
    }
  }
}

/// For each tetrahedron and slot, the tetrahedron across the opposite face
/// among `tets`, or −1.
std::vector<std::array<int, 4>> FaceNeighbours(const std::vector<Tetrahedron>& tets)
{
  std::map<std::array<int, 3>, std::pair<int, int>> open;
  std::vector<std::array<int, 4>> neighbour(tets.size(), { -1, -1, -1, -1 });
  for (size_t t = 0; t < tets.size(); ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> f = { tets[t][OppositeFaces[k][0]], tets[t][OppositeFaces[k][1]], tets[t][OppositeFaces[k][2]] };
      std::sort(f.begin(), f.end());
      const auto it = open.find(f);
      if (it == open.end())
      {
        open.emplace(f, std::make_pair(static_cast<int>(t), k));
      }
      else
      {
        neighbour[t][k] = it->second.first;
        neighbour[it->second.first][it->second.second] = static_cast<int>(t);
        open.erase(it);
      }
    }
  }
  return neighbour;
}

} // namespace

VertexChange BestInsertion(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& neighbourhood,
  int start, int newVertex, const QualityMeasure& measure, const Vec3* startPosition)
{
  VertexChange best;
  if (start < 0 || start >= static_cast<int>(neighbourhood.size()))
  {
    return best;
  }
  LocalCavity cavity(points, neighbourhood);
  const std::vector<std::array<int, 4>> neighbour = FaceNeighbours(cavity.tets);
  const Tetrahedron& s = cavity.tets[start];
  Vec3 position = startPosition ? *startPosition :
    0.25 * (cavity.points[s[0]] + cavity.points[s[1]] + cavity.points[s[2]] + cavity.points[s[3]]);
  const int p = cavity.AddPoint(position);
  std::vector<int> chosen;
  std::vector<Tetrahedron> added;
  // Two rounds: choose the cavity for p, smooth p in it, choose again.
  for (int round = 0; round < 2; ++round)
  {
    cavity.points[p] = position;
    ChooseCavity(cavity, neighbour, start, p, measure, chosen, added);
    const SmoothingResult smoothed = SmoothVertex(cavity.points, p, added, measure);
    if (smoothed.improved)
    {
      position = smoothed.position;
      cavity.points[p] = position;
    }
    const double worst = Worst(cavity.points, added, measure);
    if (!best.found || worst > best.worst)
    {
      best.found = true;
      best.worst = worst;
      best.position = position;
      best.added = cavity.ToGlobal(added, newVertex);
      std::vector<Tetrahedron> removed;
      for (int t : chosen)
      {
        removed.push_back(cavity.tets[t]);
      }
      best.removed = cavity.ToGlobal(removed);
    }
  }
  return best;
}

VertexChange BestContraction(const std::vector<Vec3>& points, int u, int v, const std::vector<Tetrahedron>& cavity,
  const MotionConstraint& uMotion, const QualityMeasure& measure)
{
  VertexChange best;
  if (u == v)
  {
    return best;
  }
  LocalCavity local(points, cavity);
  const int lu = local.Local(u), lv = local.Local(v);
  if (lu < 0 || lv < 0)
  {
    return best;
  }
  std::vector<Tetrahedron> added;
  for (Tetrahedron t : local.tets)
  {
    const int su = SlotOf(t, lu), sv = SlotOf(t, lv);
    if (su >= 0 && sv >= 0)
    {
      continue;
    }
    if (sv >= 0)
    {
      t[sv] = lu;
    }
    added.push_back(t);
  }
  const Vec3 pu = local.points[lu], pv = local.points[lv];
  std::vector<Vec3> candidates = { pu };
  if (uMotion.kind == MotionConstraint::Free)
  {
    candidates.push_back(pv);
    candidates.push_back(0.5 * (pu + pv));
  }
  for (const Vec3& c : candidates)
  {
    local.points[lu] = c;
    double worst = Worst(local.points, added, measure);
    Vec3 position = c;
    if (uMotion.kind != MotionConstraint::Fixed)
    {
      const SmoothingResult smoothed = SmoothVertex(local.points, lu, added, measure, uMotion);
      if (smoothed.improved)
      {
        worst = smoothed.worst;
        position = smoothed.position;
      }
    }
    if (!best.found || worst > best.worst)
    {
      best.found = true;
      best.worst = worst;
      best.position = position;
    }
  }
  best.added = local.ToGlobal(added);
  best.removed = cavity;
  return best;
}

} // namespace odt
