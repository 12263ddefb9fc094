// SPDX-License-Identifier: BSD-3-Clause
#include "odtDensity.h"

#include <cmath>

namespace odt
{

PowerDensity::PowerDensity(const DensityField& base, double exponent)
  : Base(base)
  , Exponent(exponent)
{
}

double PowerDensity::Evaluate(const Vec3& p) const
{
  return std::pow(this->Base.Evaluate(p), this->Exponent);
}

double PowerDensity::UpperBound() const
{
  return std::pow(this->Base.UpperBound(), this->Exponent);
}

} // namespace odt
