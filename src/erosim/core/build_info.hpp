#pragma once
// What this executable was built from, for the provenance of a report (issue 19).

namespace erosim::core {

/// `git describe --always --dirty` of the source tree at build time ("unknown" outside git).
const char* build_commit();

}  // namespace erosim::core
