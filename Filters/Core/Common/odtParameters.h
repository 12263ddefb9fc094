// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtParameters.h
 * @brief The one home of every user-visible parameter: a table per core
 *        parameter struct with the names users script against, the range
 *        and a line of help.
 *
 * A parameter struct (MesherParameters, SurfaceRemeshParameters,
 * SizingFieldParameters) holds the defaults as its member initialisers; its
 * table (a ParameterTable<Struct>) holds, for each user-visible member, the
 * VTK/ParaView property name, the odtmesh flag, the kind, the range and the
 * help text. From that one place:
 *  - the struct's check() refuses values outside the ranges (CheckRanges),
 *    with a message naming the property and the flag;
 *  - the VTK classes take their defaults from a default-constructed struct
 *    and refuse out-of-range values through check() (no silent clamping:
 *    the policy is to refuse, everywhere);
 *  - odtmesh parses and documents its flags from the tables;
 *  - a test compares the ParaView XML defaults and domains with the tables
 *    (`odtmesh --list-parameters` prints them).
 */
#ifndef odtParameters_h
#define odtParameters_h

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace odt
{

enum class ParameterKind
{
  Integer, ///< a whole number
  Real,    ///< a real number
  Flag,    ///< on/off
  Choice   ///< one of named values 0, 1, ... (an enumeration)
};

/// A closed, half-open or open interval; ±∞ for no bound.
struct ParameterRange
{
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  bool minimumOpen = false;
  bool maximumOpen = false;

  static ParameterRange Closed(double lo, double hi) { return { lo, hi, false, false }; }
  /// (lo, hi]
  static ParameterRange AboveUpTo(double lo, double hi) { return { lo, hi, true, false }; }
  /// [lo, ∞)
  static ParameterRange AtLeast(double lo) { return { lo, std::numeric_limits<double>::infinity(), false, false }; }
  /// (lo, ∞)
  static ParameterRange Above(double lo) { return { lo, std::numeric_limits<double>::infinity(), true, false }; }

  bool Contains(double v) const
  {
    return !std::isnan(v) && (this->minimumOpen ? v > this->minimum : v >= this->minimum) &&
      (this->maximumOpen ? v < this->maximum : v <= this->maximum);
  }
  /// "[0, 1]", "(0, ∞)", ...
  std::string ToString() const
  {
    std::ostringstream s;
    s.precision(12);
    const auto bound = [&](double b) {
      if (std::isinf(b))
      {
        s << (b > 0 ? "inf" : "-inf");
      }
      else
      {
        s << b;
      }
    };
    s << (this->minimumOpen ? "(" : "[");
    bound(this->minimum);
    s << ", ";
    bound(this->maximum);
    s << (this->maximumOpen || std::isinf(this->maximum) ? ")" : "]");
    return s.str();
  }
};

/// One named value of a Choice parameter.
struct ParameterChoice
{
  const char* property; ///< as in the XML enumeration ("GlobalODT")
  const char* flag;     ///< as on the odtmesh command line ("global")
};

/// One user-visible member of the parameter struct P.
template <typename P>
struct Parameter
{
  /// The VTK/ParaView property name ("NumberOfInteriorPoints").
  const char* property = "";
  /// The odtmesh flag that sets it ("--points"; for a Flag, the one that
  /// turns it on), "" if none.
  const char* flag = "";
  /// For a Flag: the odtmesh flag that turns it off ("--keep-boundary"),
  /// "" if none.
  const char* offFlag = "";
  ParameterKind kind = ParameterKind::Real;
  ParameterRange range;
  /// One line for `odtmesh --help` and the error messages.
  const char* help = "";
  std::vector<ParameterChoice> choices;
  std::function<double(const P&)> get;
  std::function<void(P&, double)> set;

  double Default() const { return this->get(P()); }
};

template <typename P>
using ParameterTable = std::vector<Parameter<P>>;

/**
 * The table entry of member `member` of P. Integer, Real and Flag members
 * (and enumerations, as Choice) are read and written as doubles.
 */
template <typename P, typename T>
Parameter<P> MakeParameter(T P::*member, const char* property, const char* flag, ParameterKind kind,
  ParameterRange range, const char* help)
{
  Parameter<P> p;
  p.property = property;
  p.flag = flag;
  p.kind = kind;
  p.range = range;
  p.help = help;
  p.get = [member](const P& s) { return static_cast<double>(s.*member); };
  p.set = [member](P& s, double v) {
    if constexpr (std::is_same_v<T, bool>)
    {
      s.*member = v != 0.0;
    }
    else
    {
      s.*member = static_cast<T>(v);
    }
  };
  return p;
}

/// A Flag: on/off, with the odtmesh flags that turn it on and off.
template <typename P>
Parameter<P> MakeFlag(bool P::*member, const char* property, const char* onFlag, const char* offFlag, const char* help)
{
  Parameter<P> p = MakeParameter(member, property, onFlag, ParameterKind::Flag, ParameterRange::Closed(0, 1), help);
  p.offFlag = offFlag;
  return p;
}

/// A Choice: an enumeration whose values 0, 1, ... are named by `choices`.
template <typename P, typename E>
Parameter<P> MakeChoice(E P::*member, const char* property, const char* flag, std::vector<ParameterChoice> choices,
  const char* help)
{
  Parameter<P> p = MakeParameter(member, property, flag, ParameterKind::Choice,
    ParameterRange::Closed(0, static_cast<double>(choices.size()) - 1), help);
  p.choices = std::move(choices);
  return p;
}

/**
 * The entry `inner` of a nested parameter struct S (a member `group` of P),
 * as an entry of P's table: the same names, range and help, read and
 * written through the member. So a stage's own parameter struct stays the
 * one home of its parameters when a larger struct holds it.
 */
template <typename P, typename S>
Parameter<P> MakeNested(S P::*group, const Parameter<S>& inner)
{
  Parameter<P> p;
  p.property = inner.property;
  p.flag = inner.flag;
  p.offFlag = inner.offFlag;
  p.kind = inner.kind;
  p.range = inner.range;
  p.help = inner.help;
  p.choices = inner.choices;
  p.get = [group, get = inner.get](const P& s) { return get(s.*group); };
  p.set = [group, set = inner.set](P& s, double v) { set(s.*group, v); };
  return p;
}

/// The property, then the odtmesh flag in parentheses when there is one.
template <typename P>
std::string ParameterName(const Parameter<P>& p)
{
  std::string name = p.property;
  if (p.flag[0] != '\0')
  {
    name += std::string(" (") + p.flag + ")";
  }
  return name;
}

/**
 * Empty when every member in `table` has a value in its range (and a whole
 * value for Integer and Choice members), else a one-line reason naming the
 * property, its range and the value.
 */
template <typename P>
std::string CheckRanges(const ParameterTable<P>& table, const P& parameters)
{
  for (const Parameter<P>& p : table)
  {
    const double v = p.get(parameters);
    const bool whole = p.kind != ParameterKind::Real;
    if (!std::isfinite(v) || !p.range.Contains(v) || (whole && v != std::floor(v)))
    {
      std::ostringstream s;
      s << ParameterName(p) << " must be " << (whole ? "a whole number " : "") << "in " << p.range.ToString()
        << ", got " << v;
      return s.str();
    }
  }
  return {};
}

/// The entry of `table` whose property is `property`, or null.
template <typename P>
const Parameter<P>* FindParameter(const ParameterTable<P>& table, const std::string& property)
{
  for (const Parameter<P>& p : table)
  {
    if (property == p.property)
    {
      return &p;
    }
  }
  return nullptr;
}

} // namespace odt

#endif
