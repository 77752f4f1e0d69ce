// The generated reference stays what the declarations say: each plugin's
// README.md holds the block `scincus plugins KIND/NAME --readme` prints, and
// docs/reference.md ends with `scincus plugins --markdown`. After changing a
// plugin's parameters or outputs, scripts/update_readmes.py rewrites both.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "test_util.h"

namespace {

using scincus::test::read_text;
using scincus::test::run_scincus;
using scincus::test::source_path;

constexpr const char* kFix = "\n(run scripts/update_readmes.py from the repository root)";

TEST(ReadmeReference, EveryPluginReadmeHoldsItsGeneratedBlock) {
  const auto listing = run_scincus("plugins --json 2>/dev/null");
  ASSERT_EQ(listing.exit_code, 0) << listing.output;
  const auto plugins = nlohmann::json::parse(listing.output)["plugins"];
  ASSERT_GE(plugins.size(), 15u);
  for (const auto& p : plugins) {
    const std::string id = p["kind"].get<std::string>() + "/" + p["name"].get<std::string>();
    const std::string readme_path = source_path("plugins/" + id + "/README.md");
    ASSERT_TRUE(scincus::test::file_exists(readme_path)) << id << " has no README.md";
    const auto block = run_scincus("plugins " + id + " --readme 2>/dev/null");
    ASSERT_EQ(block.exit_code, 0) << block.output;
    EXPECT_NE(read_text(readme_path).find(block.output), std::string::npos)
        << readme_path << " does not hold the generated reference of " << id << kFix;
  }
}

TEST(ReadmeReference, DocsReferenceIsTheWholeMarkdownReference) {
  const auto markdown = run_scincus("plugins --markdown 2>/dev/null");
  ASSERT_EQ(markdown.exit_code, 0) << markdown.output;
  const std::string doc = read_text(source_path("docs/reference.md"));
  ASSERT_GE(doc.size(), markdown.output.size()) << "docs/reference.md is shorter than the reference" << kFix;
  EXPECT_EQ(doc.substr(doc.size() - markdown.output.size()), markdown.output)
      << "docs/reference.md differs from `scincus plugins --markdown`" << kFix;
}

TEST(ReadmeReference, ReadmeNeedsExactlyOnePlugin) {
  const auto r = run_scincus("plugins sensor --readme");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("name one plugin"), std::string::npos) << r.output;
}

}  // namespace
