#include "autoscan/core/paths.h"

namespace autoscan::core {

namespace fs = std::filesystem;

std::string TidyPath(const fs::path& p) {
  const fs::path lexical = p.lexically_normal();
  std::error_code ec;
  if (!fs::exists(p, ec)) return lexical.string();
  if (fs::exists(lexical, ec) && fs::equivalent(lexical, p, ec)) return lexical.string();
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? lexical.string() : canonical.string();
}

}  // namespace autoscan::core
