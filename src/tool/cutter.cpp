#include "vcrf/cutter.h"

#include <cmath>
#include <sstream>

#include "vcrf/error.h"

namespace vcrf {

void Cutter::validate() const {
  std::ostringstream msg;
  if (!std::isfinite(ro) || !std::isfinite(ri)) {
    msg << "cutter radii must be finite numbers (Ro = " << ro << ", Ri = " << ri << ")";
    throw InputError(msg.str());
  }
  if (ro < 0 || ri < 0) {
    msg << "cutter radii must not be negative (Ro = " << ro << ", Ri = " << ri << ")";
    throw InputError(msg.str());
  }
  if (ro == 0) {
    throw InputError(
        "a ball cutter (Ro = 0) is refused: it is a sphere, so tilting it about its centre changes "
        "nothing and a second point of contact is undefined; use Ro > 0");
  }
  if (ri == 0) {
    throw InputError(
        "a flat end mill (Ri = 0) is refused: it has no pseudo-insert, so the tilt about the insert "
        "axis that VCRF relies on is undefined; use Ri > 0");
  }
}

std::string_view to_string(CutterKind kind) { return kind == CutterKind::Torus ? "torus" : "bullnose"; }

CutterKind cutter_kind_from_string(std::string_view name) {
  if (name == "torus") return CutterKind::Torus;
  if (name == "bullnose") return CutterKind::Bullnose;
  throw InputError("unknown cutter '" + std::string(name) + "' (known: torus, bullnose)");
}

}  // namespace vcrf
