// Numbers MuJoCo 2.2.2 reads but cannot run: it parses "nan" and "inf" in any numeric
// attribute of an MJCF (or URDF) file (NaN with a warning, inf silently) and compiles a model
// whose first step is not finite. vmsim refuses them first, with the file, line, element and
// attribute. Attributes that hold names (name, class, joint, body, mesh, ...) are left alone:
// a body may be named "inf".
#pragma once

#include "sim/model/xml_document.h"

namespace vmsim {

// Throws ConfigError "<file>:<line>: <element name='...'>: attribute 'A' = 'V': not finite;
// allowed: finite numbers" for the first attribute whose value is numbers, one of them not
// finite.
void checkFiniteNumbers(const XmlFile& file);

}  // namespace vmsim
