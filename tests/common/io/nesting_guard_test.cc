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
  for (int i = 0; i < n; ++i) xml += "</a>";
  xml += "</opencv_storage>\n";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("deep.xml", xml)), AllOf(HasSubstr("deep.xml"), HasSubstr("XML elements")));
}

TEST(NestingGuardTest, ShallowTextWithBracketsInQuotesAndCommentsPasses) {
  const std::string deep_in_text = "a: \"" + std::string(1000, '[') + "\" # " + std::string(1000, '{') + "\nb: [1, [2]]\n";
  EXPECT_NO_THROW(detail::RequireSafeMarkup(deep_in_text, false, "x.yml"));
  EXPECT_NO_THROW(detail::RequireSafeMarkup("<a><b/><b/><c>1</c></a>" + std::string(), true, "x.xml"));
  std::string siblings;
  for (int i = 0; i < 1000; ++i) siblings += "<m/>";
  EXPECT_NO_THROW(detail::RequireSafeMarkup("<r>" + siblings + "</r>", true, "x.xml"));
}

// Malformed XML and YAML never reach OpenCV (its parsers crashed or hung on such text).
TEST(NestingGuardTest, MalformedXmlAndYamlAreRefusedNamingFileAndLine) {
  for (const std::string text : {"<?xml version=\"1.0\"", "<?xml version=1.0?>", "<a><!-- comment", "<a><![CDATA[x",
                                 "<a b=\"1\"", "<a>< b/>", "<a></b>", "<a b>"}) {
    try {
      detail::RequireSafeMarkup(text, true, "x.xml");
      ADD_FAILURE() << text << ": accepted";
    } catch (const IoError& e) {
      EXPECT_THAT(e.what(), HasSubstr("x.xml:1: not well-formed XML")) << text;
    }
  }
  for (const std::string text : {"%YAML:1.0\na: [1, 2\n", "%YAML:1.0\na: 1\n- b\n", "%YAML:1.0\na: b: c\n"}) {
    try {
      detail::RequireSafeMarkup(text, false, "x.yml");
      ADD_FAILURE() << text << ": accepted";
    } catch (const IoError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("x.yml:"), HasSubstr("not well-formed YAML"))) << text;
    }
  }
  const std::string opencv_xml =
      "<?xml version=\"1.0\"?>\n<!-- written by OpenCV -->\n<opencv_storage>\n<K_1 type_id='opencv-matrix'>\n"
      "  <rows>3</rows><cols>3</cols><dt>d</dt>\n  <data>1. 0. 2. 0. 1. 2. 0. 0. 1.</data></K_1>\n<e/><![CDATA[<x>]]>\n"
      "</opencv_storage>\n";
  EXPECT_NO_THROW(detail::RequireSafeMarkup(opencv_xml, true, "x.xml"));
  const std::string opencv_yaml =
      "%YAML:1.0\n---\nnames:\n   - \"1\"\nK_1: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 1., 0., 2., 0., 1., 2., 0., 0., 1. ]\n";
  EXPECT_NO_THROW(detail::RequireSafeMarkup(opencv_yaml, false, "x.yml"));
}

}  // namespace
}  // namespace tcap
