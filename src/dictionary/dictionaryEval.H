// The arithmetic of #eval{ }: + - * / ^, unary minus, parentheses, numbers,
// pi, $var (resolved by the caller) and sqrt pow exp log sin cos tan asin
// acos atan abs floor ceil min max. Errors throw FatalError("Bad #eval", ..., where).
#pragma once
#include "sphCore/fatalError.H"
#include <functional>
#include <string>

namespace sph
{
// variable: value of "$name" / "${name}" (name given without '$' and braces)
double evaluateExpression(const std::string& text,
                          const std::function<double(const std::string&)>& variable,
                          const SourceLocation& where);
}
