// A FloquetResult as a parallel::run_items record, so a Floquet sweep's frequencies can be
// analysed on any rank and gathered on rank 0 bit for bit.
#pragma once

#include <string>
#include <string_view>

#include "unthrottled/analysis/floquet.h"

namespace unthrottled {

std::string floquet_record(const FloquetResult& r);
/// The result floquet_record(r) came from (every double identical).
FloquetResult floquet_from_record(std::string_view record);

}  // namespace unthrottled
