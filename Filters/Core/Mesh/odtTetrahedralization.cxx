// SPDX-License-Identifier: BSD-3-Clause
#include "odtTetrahedralization.h"

#include "odtPredicates.h"

#include <algorithm>
#include <type_traits>
#include <unordered_set>
#include <utility>

namespace odt
{

const int Tetrahedralization::FaceTable[4][3] = { { 1, 3, 2 }, { 0, 2, 3 }, { 0, 3, 1 }, { 0, 1, 2 } };

namespace
{

using Key = std::array<int, 3>;

Key SortedKey(Triangle t)
{
  if (t[0] > t[1])
    std::swap(t[0], t[1]);
  if (t[1] > t[2])
    std::swap(t[1], t[2]);
  if (t[0] > t[1])
    std::swap(t[0], t[1]);
  return t;
}

/// The rotation of t that starts with its smallest id: two triangles with
/// the same vertices have the same orientation iff these are equal.
Triangle CanonicalRotation(const Triangle& t)
{
  const int m = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
  return { t[m], t[(m + 1) % 3], t[(m + 2) % 3] };
}

Triangle Reversed(const Triangle& t)
{
  return { t[0], t[2], t[1] };
}

/// Orients q positively (swapping its first two vertices if needed); false
/// when it is flat.
bool OrientPositively(const std::vector<Vec3>& p, Tetrahedron& q)
{
  const int s = TetOrientation(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
  if (s < 0)
  {
    std::swap(q[0], q[1]);
  }
  return s != 0;
}

bool RobustlyPositive(const std::vector<Vec3>& p, const Tetrahedron& q)
{
  return IsRobustlyPositive(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
}

/// Orients a new tet positively; false unless it is robustly positive.
bool OrientNew(const std::vector<Vec3>& p, Tetrahedron& q)
{
  return OrientPositively(p, q) && RobustlyPositive(p, q);
}

} // namespace

void Tetrahedralization::Clear()
{
  *this = Tetrahedralization();
}

int Tetrahedralization::AddVertex(const Vec3& p)
{
  this->Points.push_back(p);
  this->Incident.push_back(NoTet);
  return static_cast<int>(this->Points.size()) - 1;
}

int Tetrahedralization::NewTet(const Tetrahedron& t)
{
  int id;
  if (!this->FreeTets.empty())
  {
    id = this->FreeTets.back();
    this->FreeTets.pop_back();
    this->Tets[id] = t;
  }
  else
  {
    id = static_cast<int>(this->Tets.size());
    this->Tets.push_back(t);
    this->Adjacent.emplace_back();
    this->Constrained.push_back(0);
    this->Generation.push_back(0);
  }
  this->Adjacent[id] = { -1, -1, -1, -1 };
  this->Constrained[id] = 0;
  return id;
}

void Tetrahedralization::DeleteTet(int t)
{
  this->Tets[t] = { -1, -1, -1, -1 };
  this->Adjacent[t] = { -1, -1, -1, -1 };
  this->Constrained[t] = 0;
  ++this->Generation[t];
  this->FreeTets.push_back(t);
}

int Tetrahedralization::LocalIndex(int t, int v) const
{
  const Tetrahedron& T = this->Tets[t];
  for (int k = 0; k < 4; ++k)
  {
    if (T[k] == v)
    {
      return k;
    }
  }
  return -1;
}

Triangle Tetrahedralization::GetFace(int t, int f) const
{
  const Tetrahedron& T = this->Tets[t];
  return { T[FaceTable[f][0]], T[FaceTable[f][1]], T[FaceTable[f][2]] };
}

bool Tetrahedralization::SetConstrained(int t, int f, bool constrained)
{
  const int a = this->Adjacent[t][f];
  if (!constrained && a < 0)
  {
    return false;
  }
  const auto set = [&](int u, int g) {
    if (constrained)
      this->Constrained[u] |= static_cast<std::uint8_t>(1u << g);
    else
      this->Constrained[u] &= static_cast<std::uint8_t>(~(1u << g));
  };
  set(t, f);
  if (a >= 0)
  {
    set(a >> 2, a & 3);
  }
  return true;
}

void Tetrahedralization::GetTets(std::vector<Tetrahedron>& tets) const
{
  tets.clear();
  tets.reserve(this->GetNumberOfTets());
  for (const Tetrahedron& t : this->Tets)
  {
    if (t[0] >= 0)
    {
      tets.push_back(t);
    }
  }
}

// ----------------------------------------------------------------- build

std::string Tetrahedralization::Build(
  const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets, const std::vector<Triangle>& constrained)
{
  this->Clear();
  this->Points = points;
  this->Tets = tets;
  const int n = static_cast<int>(points.size());
  const int nt = static_cast<int>(tets.size());
  for (Tetrahedron& t : this->Tets)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (t[k] < 0 || t[k] >= n)
      {
        return "a tet has a vertex id out of range";
      }
    }
    if (!OrientPositively(this->Points, t))
    {
      return "a tet is flat or has a repeated vertex";
    }
  }
  this->Adjacent.assign(nt, { -1, -1, -1, -1 });
  std::vector<std::pair<Key, int>> faces;
  faces.reserve(4 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      faces.emplace_back(SortedKey(this->GetFace(t, f)), 4 * t + f);
    }
  }
  std::sort(faces.begin(), faces.end());
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].first == faces[i].first)
    {
      ++j;
    }
    if (j - i > 2)
    {
      return "a face is shared by more than two tets";
    }
    if (j - i == 2)
    {
      this->Link(faces[i].second >> 2, faces[i].second & 3, faces[i + 1].second >> 2, faces[i + 1].second & 3);
    }
    i = j;
  }
  return this->FinishBuild(constrained);
}

std::string Tetrahedralization::BuildFromNeighbours(const std::vector<Vec3>& points,
  const std::vector<Tetrahedron>& tets, const std::vector<int>& neighbours, const std::vector<Triangle>& constrained)
{
  this->Clear();
  const int n = static_cast<int>(points.size());
  const int nt = static_cast<int>(tets.size());
  if (neighbours.size() != 4 * tets.size())
  {
    return "the neighbour list does not have 4 entries per tet";
  }
  this->Points = points;
  this->Tets = tets;
  std::vector<int> across = neighbours;
  for (int t = 0; t < nt; ++t)
  {
    Tetrahedron& T = this->Tets[t];
    for (int k = 0; k < 4; ++k)
    {
      if (T[k] < 0 || T[k] >= n)
      {
        return "a tet has a vertex id out of range";
      }
    }
    const int s = TetOrientation(points[T[0]], points[T[1]], points[T[2]], points[T[3]]);
    if (s == 0)
    {
      return "a tet is flat or has a repeated vertex";
    }
    if (s < 0)
    {
      std::swap(T[2], T[3]);
      std::swap(across[4 * t + 2], across[4 * t + 3]);
    }
  }
  this->Adjacent.assign(nt, { -1, -1, -1, -1 });
  for (int t = 0; t < nt; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int u = across[4 * t + f];
      if (u < 0)
      {
        continue;
      }
      if (u >= nt)
      {
        return "a neighbour id is out of range";
      }
      // The face of u shared with t is opposite u's vertex that t lacks.
      int g = -1;
      for (int k = 0; k < 4; ++k)
      {
        if (this->LocalIndex(t, this->Tets[u][k]) < 0)
        {
          g = k;
        }
      }
      if (g < 0 || SortedKey(this->GetFace(u, g)) != SortedKey(this->GetFace(t, f)))
      {
        return "the neighbour list does not match the tets";
      }
      this->Adjacent[t][f] = 4 * u + g;
    }
  }
  for (int t = 0; t < nt; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int a = this->Adjacent[t][f];
      if (a >= 0 && this->Adjacent[a >> 2][a & 3] != 4 * t + f)
      {
        return "the neighbour list is not symmetric";
      }
    }
  }
  return this->FinishBuild(constrained);
}

std::string Tetrahedralization::FinishBuild(const std::vector<Triangle>& constrained)
{
  const int nt = static_cast<int>(this->Tets.size());
  std::vector<Key> keys;
  keys.reserve(constrained.size());
  for (const Triangle& t : constrained)
  {
    keys.push_back(SortedKey(t));
  }
  std::sort(keys.begin(), keys.end());
  this->Constrained.assign(nt, 0);
  for (int t = 0; t < nt; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      const bool listed = std::binary_search(keys.begin(), keys.end(), SortedKey(this->GetFace(t, f)));
      if (this->Adjacent[t][f] < 0 && !listed)
      {
        return "a boundary face of the tets is not one of the constraining triangles";
      }
      if (listed)
      {
        this->Constrained[t] |= static_cast<std::uint8_t>(1u << f);
      }
    }
  }
  this->Generation.assign(nt, 0);
  this->Incident.assign(this->Points.size(), NoTet);
  for (int t = 0; t < nt; ++t)
  {
    for (int v : this->Tets[t])
    {
      this->Incident[v] = t;
    }
  }
  return {};
}

// --------------------------------------------------------------- queries

void Tetrahedralization::GetStar(int v, std::vector<int>& tets) const
{
  tets.clear();
  const int start = this->Incident[v];
  if (start == NoTet)
  {
    return;
  }
  // Stars are small (tens of tets): a linear membership test beats any set.
  // A large one (a UV sphere's pole, a vertex on a fan of thin boundary
  // triangles: hundreds of tets, and asked for many times by the region
  // repair) switches to a hash set instead of going quadratic.
  constexpr size_t LinearStar = 64;
  std::unordered_set<int> seen;
  tets.push_back(start);
  for (size_t i = 0; i < tets.size(); ++i)
  {
    const int t = tets[i];
    const Tetrahedron& T = this->Tets[t];
    for (int f = 0; f < 4; ++f)
    {
      if (T[f] == v)
      {
        continue; // the face opposite v does not contain it
      }
      const int u = this->GetNeighbour(t, f);
      if (u == NoTet)
      {
        continue;
      }
      if (tets.size() <= LinearStar)
      {
        if (std::find(tets.begin(), tets.end(), u) == tets.end())
        {
          tets.push_back(u);
        }
        continue;
      }
      if (seen.empty())
      {
        seen.insert(tets.begin(), tets.end());
      }
      if (seen.insert(u).second)
      {
        tets.push_back(u);
      }
    }
  }
}

void Tetrahedralization::GetVertexNeighbours(int v, std::vector<int>& vertices) const
{
  std::vector<int> star;
  this->GetStar(v, star);
  vertices.clear();
  for (int t : star)
  {
    for (int w : this->Tets[t])
    {
      if (w != v)
      {
        vertices.push_back(w);
      }
    }
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
}

bool Tetrahedralization::GetEdgeRing(int t, int a, int b, std::vector<int>& ring) const
{
  ring.clear();
  const auto others = [&](int u, int& x, int& y) {
    x = y = -1;
    for (int k = 0; k < 4; ++k)
    {
      const int w = this->Tets[u][k];
      if (w != a && w != b)
      {
        (x < 0 ? x : y) = k;
      }
    }
  };
  // Walks from t across the face opposite local vertex `exit`, then on
  // around the edge, appending tets, until back at t (true) or at the
  // boundary (false).
  const auto walk = [&](int exit, std::vector<int>& out) {
    int u = t, e = exit;
    while (true)
    {
      const int next = this->GetNeighbour(u, e);
      if (next == NoTet)
      {
        return false;
      }
      if (next == t)
      {
        return true;
      }
      const int entered = this->GetNeighbourFace(u, e);
      int x, y;
      others(next, x, y);
      e = x == entered ? y : x;
      u = next;
      out.push_back(u);
      if (out.size() > this->Tets.size())
      {
        return false; // corrupt adjacency; never loop forever
      }
    }
  };
  int x, y;
  others(t, x, y);
  if (x < 0 || y < 0)
  {
    return false;
  }
  std::vector<int> forward;
  ring.push_back(t);
  if (walk(x, forward))
  {
    ring.insert(ring.end(), forward.begin(), forward.end());
    return true;
  }
  std::vector<int> backward;
  walk(y, backward);
  ring.assign(backward.rbegin(), backward.rend());
  ring.push_back(t);
  ring.insert(ring.end(), forward.begin(), forward.end());
  return false;
}

int Tetrahedralization::FindEdge(int a, int b) const
{
  std::vector<int> star;
  this->GetStar(a, star);
  for (int t : star)
  {
    if (this->LocalIndex(t, b) >= 0)
    {
      return t;
    }
  }
  return NoTet;
}

void Tetrahedralization::GetCavityBoundary(
  const std::vector<int>& cavity, std::vector<std::array<int, 2>>& faces) const
{
  std::vector<int> sorted(cavity);
  std::sort(sorted.begin(), sorted.end());
  faces.clear();
  for (int t : cavity)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int u = this->GetNeighbour(t, f);
      if (u == NoTet || !std::binary_search(sorted.begin(), sorted.end(), u))
      {
        faces.push_back({ t, f });
      }
    }
  }
}

// ---------------------------------------------------------- modification

struct Tetrahedralization::Plan
{
  struct OldFace
  {
    Key key;
    Triangle oriented; ///< seen from inside the cavity
    int outer;         ///< adjacency code of the tet outside, or −1
    bool constrained;
  };
  std::vector<OldFace> boundary;
  std::vector<Key> innerConstrained;
  std::vector<std::array<int, 2>> pairs;       ///< new interior faces (replacement codes)
  std::vector<char> pairConstrained;
  std::vector<std::pair<int, int>> outerLinks; ///< (new face code, boundary index)
};

bool Tetrahedralization::MakePlan(const std::vector<int>& cavity, const std::vector<Tetrahedron>& replacement,
  bool checkOrientation, Plan& plan) const
{
  const int n = static_cast<int>(this->Points.size());
  std::vector<int> members(cavity);
  std::sort(members.begin(), members.end());
  for (size_t i = 0; i < members.size(); ++i)
  {
    const int t = members[i];
    if (t < 0 || t >= static_cast<int>(this->Tets.size()) || !this->IsAlive(t) || (i > 0 && members[i - 1] == t))
    {
      return false;
    }
  }
  for (const Tetrahedron& q : replacement)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (q[k] < 0 || q[k] >= n)
      {
        return false;
      }
    }
    if (checkOrientation && !RobustlyPositive(this->Points, q))
    {
      return false;
    }
  }
  for (int t : cavity)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int a = this->Adjacent[t][f];
      if (a >= 0 && std::binary_search(members.begin(), members.end(), a >> 2))
      {
        if (this->IsConstrained(t, f))
        {
          plan.innerConstrained.push_back(SortedKey(this->GetFace(t, f)));
        }
        continue;
      }
      const Triangle face = this->GetFace(t, f);
      plan.boundary.push_back({ SortedKey(face), CanonicalRotation(face), a, this->IsConstrained(t, f) });
    }
  }
  std::sort(plan.boundary.begin(), plan.boundary.end(),
    [](const Plan::OldFace& x, const Plan::OldFace& y) { return x.key < y.key; });

  struct NewFace
  {
    Key key;
    int code; ///< 4 × replacement index + face
  };
  std::vector<NewFace> faces;
  faces.reserve(4 * replacement.size());
  for (size_t i = 0; i < replacement.size(); ++i)
  {
    const Tetrahedron& q = replacement[i];
    for (int f = 0; f < 4; ++f)
    {
      faces.push_back({ SortedKey({ q[FaceTable[f][0]], q[FaceTable[f][1]], q[FaceTable[f][2]] }),
        static_cast<int>(4 * i + f) });
    }
  }
  std::sort(faces.begin(), faces.end(), [](const NewFace& x, const NewFace& y) { return x.key < y.key; });
  const auto orientedFace = [&](int code) {
    const Tetrahedron& q = replacement[code >> 2];
    const int f = code & 3;
    return Triangle{ q[FaceTable[f][0]], q[FaceTable[f][1]], q[FaceTable[f][2]] };
  };

  // Match: pairs of new faces are interior, single ones the old boundary.
  std::vector<Key> pairKeys;
  size_t b = 0;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key)
    {
      ++j;
    }
    if (j - i > 2)
    {
      return false;
    }
    if (j - i == 2)
    {
      if (CanonicalRotation(orientedFace(faces[i].code)) !=
        CanonicalRotation(Reversed(orientedFace(faces[i + 1].code))))
      {
        return false;
      }
      plan.pairs.push_back({ faces[i].code, faces[i + 1].code });
      pairKeys.push_back(faces[i].key);
    }
    else
    {
      // Both lists are sorted: an old boundary face skipped here is one no
      // new tet has.
      if (b >= plan.boundary.size() || plan.boundary[b].key != faces[i].key ||
        plan.boundary[b].oriented != CanonicalRotation(orientedFace(faces[i].code)))
      {
        return false;
      }
      plan.outerLinks.emplace_back(faces[i].code, static_cast<int>(b));
      ++b;
    }
    i = j;
  }
  if (b != plan.boundary.size())
  {
    return false;
  }
  plan.pairConstrained.assign(pairKeys.size(), 0);
  for (const Key& k : plan.innerConstrained)
  {
    const auto it = std::find(pairKeys.begin(), pairKeys.end(), k);
    if (it == pairKeys.end())
    {
      return false;
    }
    plan.pairConstrained[it - pairKeys.begin()] = 1;
  }
  return true;
}

bool Tetrahedralization::CanReplaceCavity(
  const std::vector<int>& cavity, const std::vector<Tetrahedron>& replacement, bool checkOrientation) const
{
  Plan plan;
  return this->MakePlan(cavity, replacement, checkOrientation, plan);
}

bool Tetrahedralization::ReplaceCavity(const std::vector<int>& cavity, const std::vector<Tetrahedron>& replacement,
  std::vector<int>* created, bool checkOrientation)
{
  Plan plan;
  if (!this->MakePlan(cavity, replacement, checkOrientation, plan))
  {
    return false;
  }
  std::vector<int> cavityVertices;
  for (int t : cavity)
  {
    cavityVertices.insert(cavityVertices.end(), this->Tets[t].begin(), this->Tets[t].end());
    this->DeleteTet(t);
  }
  std::vector<int> ids(replacement.size());
  for (size_t i = 0; i < replacement.size(); ++i)
  {
    ids[i] = this->NewTet(replacement[i]);
  }
  for (const auto& [code, index] : plan.outerLinks)
  {
    const int t = ids[code >> 2], f = code & 3;
    const Plan::OldFace& old = plan.boundary[index];
    if (old.outer >= 0)
    {
      this->Link(t, f, old.outer >> 2, old.outer & 3);
    }
    if (old.constrained)
    {
      this->Constrained[t] |= static_cast<std::uint8_t>(1u << f);
    }
  }
  for (size_t i = 0; i < plan.pairs.size(); ++i)
  {
    const int t = ids[plan.pairs[i][0] >> 2], f = plan.pairs[i][0] & 3;
    const int u = ids[plan.pairs[i][1] >> 2], g = plan.pairs[i][1] & 3;
    this->Link(t, f, u, g);
    if (plan.pairConstrained[i])
    {
      this->Constrained[t] |= static_cast<std::uint8_t>(1u << f);
      this->Constrained[u] |= static_cast<std::uint8_t>(1u << g);
    }
  }
  for (int v : cavityVertices)
  {
    this->Incident[v] = NoTet;
  }
  for (size_t i = 0; i < replacement.size(); ++i)
  {
    for (int v : replacement[i])
    {
      this->Incident[v] = ids[i];
    }
  }
  if (created)
  {
    *created = std::move(ids);
  }
  return true;
}

// ------------------------------------------------------------------ flips

bool Tetrahedralization::PlanFlip23(
  int t, int f, std::vector<int>& cavity, std::vector<Tetrahedron>& replacement) const
{
  const int u = this->GetNeighbour(t, f);
  if (u == NoTet || this->IsConstrained(t, f))
  {
    return false;
  }
  const Triangle abc = this->GetFace(t, f); // (a, b, c, p) is positive
  const int p = this->Tets[t][f];
  const int q = this->Tets[u][this->GetNeighbourFace(t, f)];
  cavity = { t, u };
  replacement = { { abc[0], abc[1], q, p }, { abc[1], abc[2], q, p }, { abc[2], abc[0], q, p } };
  for (const Tetrahedron& r : replacement)
  {
    if (!RobustlyPositive(this->Points, r))
    {
      return false;
    }
  }
  return true;
}

bool Tetrahedralization::PlanFlip32(
  int t, int a, int b, std::vector<int>& cavity, std::vector<Tetrahedron>& replacement) const
{
  if (!this->GetEdgeRing(t, a, b, cavity) || cavity.size() != 3)
  {
    return false;
  }
  std::vector<int> apexes;
  for (int u : cavity)
  {
    for (int w : this->Tets[u])
    {
      if (w != a && w != b && std::find(apexes.begin(), apexes.end(), w) == apexes.end())
      {
        apexes.push_back(w);
      }
    }
  }
  if (apexes.size() != 3)
  {
    return false;
  }
  Tetrahedron top = { apexes[0], apexes[1], apexes[2], a };
  Tetrahedron bottom = { apexes[0], apexes[1], apexes[2], b };
  if (!OrientNew(this->Points, top) || !OrientNew(this->Points, bottom))
  {
    return false;
  }
  replacement = { top, bottom };
  return true;
}

bool Tetrahedralization::PlanFlip44(
  int t, int a, int b, int p, int q, std::vector<int>& cavity, std::vector<Tetrahedron>& replacement) const
{
  if (!this->GetEdgeRing(t, a, b, cavity) || cavity.size() != 4)
  {
    return false;
  }
  std::vector<int> apexes;
  for (int u : cavity)
  {
    for (int w : this->Tets[u])
    {
      if (w != a && w != b && w != p && w != q && std::find(apexes.begin(), apexes.end(), w) == apexes.end())
      {
        apexes.push_back(w);
      }
    }
  }
  if (apexes.size() != 2)
  {
    return false; // p and q are not two of the four ring vertices
  }
  replacement.clear();
  for (int c : apexes)
  {
    for (int end : { a, b })
    {
      Tetrahedron r = { p, q, c, end };
      if (!OrientNew(this->Points, r))
      {
        return false;
      }
      replacement.push_back(r);
    }
  }
  return true;
}

bool Tetrahedralization::Flip23(int t, int f, std::vector<int>* created)
{
  std::vector<int> cavity;
  std::vector<Tetrahedron> replacement;
  if (!this->PlanFlip23(t, f, cavity, replacement))
  {
    return false;
  }
  // Direct update (the hot path of the flip repair; the same result as
  // ReplaceCavity). New tet k is (x, y, q, p) for the edge xy of the face
  // abc, z the third vertex: its faces opposite x and y are shared with the
  // neighbouring new tets, opposite q with t's old neighbour across the
  // face opposite z, opposite p with u's.
  const int u = cavity[1];
  const Triangle abc = this->GetFace(t, f);
  int outerT[3], outerU[3];
  bool constrainedT[3], constrainedU[3];
  for (int k = 0; k < 3; ++k)
  {
    const int z = abc[(k + 2) % 3];
    const int ft = this->LocalIndex(t, z), fu = this->LocalIndex(u, z);
    outerT[k] = this->Adjacent[t][ft];
    outerU[k] = this->Adjacent[u][fu];
    constrainedT[k] = this->IsConstrained(t, ft);
    constrainedU[k] = this->IsConstrained(u, fu);
  }
  this->DeleteTet(t);
  this->DeleteTet(u);
  int ids[3];
  for (int k = 0; k < 3; ++k)
  {
    ids[k] = this->NewTet(replacement[k]);
  }
  for (int k = 0; k < 3; ++k)
  {
    const int id = ids[k];
    this->Link(id, 0, ids[(k + 1) % 3], 1);
    if (outerT[k] >= 0)
    {
      this->Link(id, 2, outerT[k] >> 2, outerT[k] & 3);
    }
    if (outerU[k] >= 0)
    {
      this->Link(id, 3, outerU[k] >> 2, outerU[k] & 3);
    }
    this->Constrained[id] = static_cast<std::uint8_t>((constrainedT[k] ? 4u : 0u) | (constrainedU[k] ? 8u : 0u));
    for (int v : replacement[k])
    {
      this->Incident[v] = id;
    }
  }
  if (created)
  {
    created->assign(ids, ids + 3);
  }
  return true;
}

bool Tetrahedralization::Flip32(int t, int a, int b, std::vector<int>* created)
{
  std::vector<int> cavity;
  std::vector<Tetrahedron> replacement;
  if (!this->PlanFlip32(t, a, b, cavity, replacement))
  {
    return false;
  }
  // Direct update. The new tets are (v0, v1, v2, a) and (w0, w1, w2, b) on
  // the ring vertices; the face of the first opposite v_i is the face
  // opposite b of the old tet holding the other two ring vertices, that of
  // the second opposite w_i the one opposite a; they share their face
  // opposite a (resp. b).
  struct Old
  {
    int ring[2];
    int oppositeA, oppositeB;
    bool constrainedA, constrainedB;
  } old[3];
  for (int k = 0; k < 3; ++k)
  {
    const int r = cavity[k];
    int n = 0;
    for (int i = 0; i < 4; ++i)
    {
      const int w = this->Tets[r][i];
      if (w != a && w != b)
      {
        if (this->IsConstrained(r, i))
        {
          return false; // a face through the edge is a constraint
        }
        old[k].ring[n++] = w;
      }
    }
    const int la = this->LocalIndex(r, a), lb = this->LocalIndex(r, b);
    old[k].oppositeA = this->Adjacent[r][la];
    old[k].oppositeB = this->Adjacent[r][lb];
    old[k].constrainedA = this->IsConstrained(r, la);
    old[k].constrainedB = this->IsConstrained(r, lb);
  }
  const auto holding = [&](int x, int y) {
    for (const Old& o : old)
    {
      if ((o.ring[0] == x && o.ring[1] == y) || (o.ring[0] == y && o.ring[1] == x))
      {
        return &o;
      }
    }
    return static_cast<const Old*>(nullptr);
  };
  for (int r : cavity)
  {
    this->DeleteTet(r);
  }
  int ids[2];
  for (int k = 0; k < 2; ++k)
  {
    ids[k] = this->NewTet(replacement[k]);
  }
  this->Link(ids[0], 3, ids[1], 3);
  for (int k = 0; k < 2; ++k)
  {
    const Tetrahedron& T = replacement[k];
    for (int i = 0; i < 3; ++i)
    {
      const Old* o = holding(T[(i + 1) % 3], T[(i + 2) % 3]);
      const int code = k == 0 ? o->oppositeB : o->oppositeA;
      if (code >= 0)
      {
        this->Link(ids[k], i, code >> 2, code & 3);
      }
      if (k == 0 ? o->constrainedB : o->constrainedA)
      {
        this->Constrained[ids[k]] |= static_cast<std::uint8_t>(1u << i);
      }
    }
    for (int v : T)
    {
      this->Incident[v] = ids[k];
    }
  }
  if (created)
  {
    created->assign(ids, ids + 2);
  }
  return true;
}

bool Tetrahedralization::Flip44(int t, int a, int b, int p, int q, std::vector<int>* created)
{
  std::vector<int> cavity;
  std::vector<Tetrahedron> replacement;
  return this->PlanFlip44(t, a, b, p, q, cavity, replacement) &&
    this->ReplaceCavity(cavity, replacement, created, false);
}

bool Tetrahedralization::CanFlip23(int t, int f) const
{
  std::vector<int> cavity;
  std::vector<Tetrahedron> replacement;
  return this->PlanFlip23(t, f, cavity, replacement); // it checks all Flip23 needs
}

bool Tetrahedralization::CanFlip32(int t, int a, int b) const
{
  std::vector<int> cavity;
  std::vector<Tetrahedron> replacement;
  if (!this->PlanFlip32(t, a, b, cavity, replacement))
  {
    return false;
  }
  for (int r : cavity)
  {
    for (int i = 0; i < 4; ++i)
    {
      const int w = this->Tets[r][i];
      if (w != a && w != b && this->IsConstrained(r, i))
      {
        return false;
      }
    }
  }
  return true;
}

bool Tetrahedralization::CanFlip44(int t, int a, int b, int p, int q) const
{
  std::vector<int> cavity;
  std::vector<Tetrahedron> replacement;
  return this->PlanFlip44(t, a, b, p, q, cavity, replacement) && this->CanReplaceCavity(cavity, replacement, false);
}

// ----------------------------------------------------------------- checks

std::string Tetrahedralization::Validate(const std::vector<Triangle>* constrained) const
{
  const int n = static_cast<int>(this->Points.size());
  const int nt = static_cast<int>(this->Tets.size());
  const auto where = [](int t) { return " (tet " + std::to_string(t) + ")"; };
  if (this->Adjacent.size() != this->Tets.size() || this->Constrained.size() != this->Tets.size() ||
    this->Generation.size() != this->Tets.size() || this->Incident.size() != this->Points.size())
  {
    return "array sizes disagree";
  }
  std::vector<char> freeSlot(nt, 0);
  for (int t : this->FreeTets)
  {
    if (t < 0 || t >= nt || freeSlot[t] || this->IsAlive(t))
    {
      return "the free list holds a live, repeated or invalid slot" + where(t);
    }
    freeSlot[t] = 1;
  }
  std::vector<char> used(n, 0);
  std::vector<Key> constrainedFaces;
  for (int t = 0; t < nt; ++t)
  {
    if (!this->IsAlive(t))
    {
      if (!freeSlot[t])
      {
        return "a dead slot is not on the free list" + where(t);
      }
      continue;
    }
    const Tetrahedron& T = this->Tets[t];
    for (int k = 0; k < 4; ++k)
    {
      if (T[k] < 0 || T[k] >= n)
      {
        return "a vertex id is out of range" + where(t);
      }
      used[T[k]] = 1;
    }
    if (TetOrientation(this->Points[T[0]], this->Points[T[1]], this->Points[T[2]], this->Points[T[3]]) <= 0)
    {
      return "a tet is not positively oriented (exact test)" + where(t);
    }
    for (int f = 0; f < 4; ++f)
    {
      const int a = this->Adjacent[t][f];
      if (a < 0)
      {
        if (!this->IsConstrained(t, f))
        {
          return "a face without a neighbour is not constrained" + where(t);
        }
      }
      else
      {
        const int u = a >> 2, g = a & 3;
        if (u >= nt || !this->IsAlive(u))
        {
          return "a neighbour is dead or out of range" + where(t);
        }
        if (this->Adjacent[u][g] != 4 * t + f)
        {
          return "adjacency is not symmetric" + where(t);
        }
        const Triangle mine = this->GetFace(t, f), theirs = this->GetFace(u, g);
        if (CanonicalRotation(mine) != CanonicalRotation(Reversed(theirs)))
        {
          return "neighbours do not share the face with opposite orientations" + where(t);
        }
        if (this->IsConstrained(t, f) != this->IsConstrained(u, g))
        {
          return "a constrained flag differs on the two sides of a face" + where(t);
        }
      }
      if (this->IsConstrained(t, f) && (a < 0 || t < (a >> 2)))
      {
        constrainedFaces.push_back(SortedKey(this->GetFace(t, f)));
      }
    }
  }
  for (int v = 0; v < n; ++v)
  {
    const int t = this->Incident[v];
    if (t == NoTet)
    {
      if (used[v])
      {
        return "vertex " + std::to_string(v) + " is in a tet but has no incident tet";
      }
      continue;
    }
    if (t < 0 || t >= nt || !this->IsAlive(t) || this->LocalIndex(t, v) < 0)
    {
      return "the incident tet of vertex " + std::to_string(v) + " does not contain it";
    }
  }
  if (constrained)
  {
    std::vector<Key> expected;
    for (const Triangle& t : *constrained)
    {
      expected.push_back(SortedKey(t));
    }
    std::sort(expected.begin(), expected.end());
    std::sort(constrainedFaces.begin(), constrainedFaces.end());
    if (expected != constrainedFaces)
    {
      return "the constrained faces (" + std::to_string(constrainedFaces.size()) +
        ") are not exactly the constraining triangles (" + std::to_string(expected.size()) + ")";
    }
  }
  return {};
}

void Tetrahedralization::SortTets()
{
  // The key: the tet's largest vertex id. Free vertices come after the
  // boundary ones and are in spatial order (the sampler sorts them), so
  // this puts tets that are near in space near in memory; ties keep the
  // old order (deterministic).
  std::vector<std::pair<int, int>> order; // (key, old id)
  order.reserve(this->Tets.size() - this->FreeTets.size());
  for (int t = 0; t < static_cast<int>(this->Tets.size()); ++t)
  {
    if (this->IsAlive(t))
    {
      const Tetrahedron& T = this->Tets[t];
      order.emplace_back(std::max({ T[0], T[1], T[2], T[3] }), t);
    }
  }
  std::sort(order.begin(), order.end());
  std::vector<int> renamed(this->Tets.size(), NoTet);
  for (size_t i = 0; i < order.size(); ++i)
  {
    renamed[order[i].second] = static_cast<int>(i);
  }
  // One array at a time, so that at most one extra copy is alive; with
  // room for the tets flips add (a full array's growth by doubling, copy
  // and all, would be the run's peak of memory at 3 million tets).
  const size_t room = order.size() + order.size() / 16 + 64;
  const auto permute = [&](auto& values) {
    std::remove_reference_t<decltype(values)> sorted;
    sorted.reserve(room);
    sorted.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i)
    {
      sorted[i] = values[order[i].second];
    }
    values.swap(sorted);
  };
  permute(this->Tets);
  permute(this->Constrained);
  permute(this->Generation);
  permute(this->Adjacent);
  for (std::array<int, 4>& adjacent : this->Adjacent)
  {
    for (int& a : adjacent)
    {
      if (a >= 0)
      {
        a = 4 * renamed[a >> 2] + (a & 3);
      }
    }
  }
  for (int& t : this->Incident)
  {
    if (t >= 0)
    {
      t = renamed[t];
    }
  }
  this->FreeTets.clear();
}

std::size_t Tetrahedralization::MemoryBytes() const
{
  return this->Points.capacity() * sizeof(Vec3) + this->Incident.capacity() * sizeof(int) +
    this->Tets.capacity() * sizeof(Tetrahedron) + this->Adjacent.capacity() * sizeof(std::array<int, 4>) +
    this->Constrained.capacity() + this->Generation.capacity() * sizeof(std::uint32_t) +
    this->FreeTets.capacity() * sizeof(int);
}

} // namespace odt
