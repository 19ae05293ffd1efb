// Shared campaign test helper: a Dispersions with every spread zero, from which a test
// switches on the one dispersion it examines.
#pragma once

#include "unthrottled/campaign/dispersions.h"

namespace unthrottled::testing {

/// Every spread zero (a run is then the nominal flight), the full model.
inline Dispersions no_dispersions() { return without_spreads(Dispersions{}); }

}  // namespace unthrottled::testing
