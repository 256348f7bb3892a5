// The fuzz corpora replayed through the fuzz targets' parsers in the ordinary build: every seed
// and every finding of tools/fuzz.sh (fuzz/corpus/NAME/finding-*) stays an answered input, a
// parse or one InputError, never a crash or another exception (docs/reliability.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "autoscan/core/errors.h"
#include "fuzz_targets.h"
#include "test_support.h"

namespace autoscan::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> Bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path Corpus() { return test::SourcePath("fuzz/corpus"); }

TEST(FuzzReplay, EveryTargetHasACorpusAndEveryCorpusATarget) {
  std::set<std::string> targets, corpora;
  for (const Target& t : Targets()) targets.insert(t.name);
  for (const auto& entry : fs::directory_iterator(Corpus())) {
    if (entry.is_directory()) corpora.insert(entry.path().filename().string());
  }
  EXPECT_EQ(targets, corpora);
}

TEST(FuzzReplay, EverySeedParsesAndEveryFindingIsAnswered) {
  int files = 0;
  for (const Target& t : Targets()) {
    for (const auto& entry : fs::directory_iterator(Corpus() / t.name)) {
      const std::vector<std::uint8_t> bytes = Bytes(entry.path());
      ++files;
      EXPECT_NO_THROW(RunOne(t, bytes.data(), bytes.size())) << entry.path();
      // A seed is a good file of its kind: it parses (findings may be refused).
      if (entry.path().filename().string().rfind("finding-", 0) == 0) continue;
      const fs::path copy =
          fs::temp_directory_path() / ("autoscan_seed_" + std::to_string(files) + t.extension);
      fs::copy_file(entry.path(), copy, fs::copy_options::overwrite_existing);
      EXPECT_NO_THROW(t.parse(copy.string())) << entry.path();
      fs::remove(copy);
    }
  }
  EXPECT_GE(files, static_cast<int>(Targets().size()));
}

TEST(FuzzReplay, TruncatedSeedsAreAnswered) {
  // Every prefix length of every seed up to 64 bytes, then every 97th: what a cut download is.
  for (const Target& t : Targets()) {
    for (const auto& entry : fs::directory_iterator(Corpus() / t.name)) {
      const std::vector<std::uint8_t> bytes = Bytes(entry.path());
      for (std::size_t n = 0; n < bytes.size(); n += (n < 64 ? 1 : 97)) {
        EXPECT_NO_THROW(RunOne(t, bytes.data(), n)) << entry.path() << " cut at " << n;
      }
    }
  }
}

}  // namespace
}  // namespace autoscan::fuzz
