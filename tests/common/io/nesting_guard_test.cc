#include "common/io/nesting_guard.h"

#include <string>
#include <utility>
#include <vector>

#include "common/io/calibration_io.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Issue 18: OpenCV's FileStorage overflowed the stack on 100k nested sequences or maps.
TEST(NestingGuardTest, DeepYamlAndXmlCalibrationsAreRefusedBeforeOpenCv) {
  ScratchDir dir;
  const int n = 100000;
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("flow.yml", "%YAML:1.0\nnames: " + std::string(n, '[') + std::string(n, ']') + "\n")),
                  AllOf(HasSubstr("flow.yml:2"), HasSubstr("deeper than 64")));
  std::string maps = "%YAML:1.0\nnames: ";
  for (int i = 0; i < n; ++i) maps += "{a: ";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("maps.yml", maps)), HasSubstr("maps.yml"));
  std::string dashes = "%YAML:1.0\nnames:\n";
  for (int i = 0; i < n; ++i) dashes += "- ";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("block.yml", dashes + "x\n")), AllOf(HasSubstr("block.yml:3"), HasSubstr("nested sequences")));
  std::string indent = "%YAML:1.0\nnames:\n";
  for (int i = 0; i < 300; ++i) indent += std::string(i, ' ') + "-\n";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("indent.yml", indent)), HasSubstr("indented more than 256"));
  std::string xml = "<?xml version=\"1.0\"?>\n<opencv_storage>";
  for (int i = 0; i < n; ++i) xml += "<a>";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("deep.xml", xml)), AllOf(HasSubstr("deep.xml"), HasSubstr("XML elements")));
}

TEST(NestingGuardTest, ShallowTextWithBracketsInQuotesAndCommentsPasses) {
  const std::string deep_in_text = "a: \"" + std::string(1000, '[') + "\" # " + std::string(1000, '{') + "\nb: [1, [2]]\n";
  EXPECT_NO_THROW(detail::RequireShallowNesting(deep_in_text, false, "x.yml"));
  EXPECT_NO_THROW(detail::RequireShallowNesting("<a><b/><b/><c>1</c></a>" + std::string(), true, "x.xml"));
  std::string siblings;
  for (int i = 0; i < 1000; ++i) siblings += "<m/>";
  EXPECT_NO_THROW(detail::RequireShallowNesting("<r>" + siblings + "</r>", true, "x.xml"));
}

// Malformed XML never reaches OpenCV (its parser crashed on such markup); each case
// names what is wrong.
TEST(NestingGuardTest, MalformedXmlMarkupIsRefusedNamingWhatIsWrong) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<?xml version=\"1.0\"", "is not closed"},
      {"<?xml version=1.0?>", "not quoted"},
      {"<?xml version=\"1.0?>", "not closed"},
      {"<a><!-- comment", "a comment is not closed"},
      {"<a><![CDATA[x", "CDATA section is not closed"},
      {"<a b=\"1\"", "a start tag is not closed"},
      {"<a>< b/>", "has no name"},
      {"<a></a", "an end tag lacks its '>'"},
      {"<a b>", "lacks its '='"},
  };
  for (const auto& [text, message] : cases) {
    try {
      detail::RequireShallowNesting(text, true, "x.xml");
      ADD_FAILURE() << text << ": accepted";
    } catch (const IoError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("x.xml:1: not well-formed XML"), HasSubstr(message))) << text;
    }
  }
  const std::string opencv =
      "<?xml version=\"1.0\"?>\n<!-- written by OpenCV -->\n<opencv_storage>\n<K_1 type_id='opencv-matrix'>\n"
      "  <rows>3</rows><cols>3</cols><dt>d</dt>\n  <data>1. 0. 2. 0. 1. 2. 0. 0. 1.</data></K_1>\n<e/><![CDATA[<x>]]>\n"
      "</opencv_storage>\n";
  EXPECT_NO_THROW(detail::RequireShallowNesting(opencv, true, "x.xml"));
}

}  // namespace
}  // namespace tcap
