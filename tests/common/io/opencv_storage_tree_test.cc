#include "common/io/opencv_storage_tree.h"

#include <string>

#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

// The same content in OpenCV's YAML and XML syntax gives the same tree: numbers plain,
// strings quoted, matrices as maps of rows, cols, dt and data.
TEST(OpenCvStorageTreeTest, YamlAndXmlGiveTheSameTree) {
  ScratchDir dir;
  const std::string yaml =
      "%YAML:1.0\n---\nnames:\n   - \"7\"\n   - \"8\"\nW_7: 640\nK_7: !!opencv-matrix\n   rows: 1\n   cols: 2\n   dt: d\n   data: [ 1.5, -2. ]\n";
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<opencv_storage>\n<names>\n  \"7\" \"8\"</names>\n<W_7>640</W_7>\n<K_7 type_id=\"opencv-matrix\">\n"
      "  <rows>1</rows>\n  <cols>2</cols>\n  <dt>d</dt>\n  <data>\n    1.5 -2.</data></K_7>\n</opencv_storage>\n";
  for (const char* name : {"c.yml", "c.xml"}) {
    SCOPED_TRACE(name);
    const YAML::Node root = detail::LoadOpenCvStorageTree(dir.Write(name, std::string(name) == "c.yml" ? yaml : xml));
    ASSERT_TRUE(root["names"].IsSequence());
    ASSERT_EQ(root["names"].size(), 2u);
    EXPECT_EQ(root["names"][0].Scalar(), "7");
    EXPECT_EQ(root["names"][1].Scalar(), "8");
    EXPECT_TRUE(detail::IsQuotedScalar(root["names"][0]));
    EXPECT_FALSE(detail::IsQuotedScalar(root["W_7"]));
    EXPECT_EQ(root["W_7"].as<int>(), 640);
    const YAML::Node k = root["K_7"];
    ASSERT_TRUE(k.IsMap());
    EXPECT_EQ(k["rows"].as<int>(), 1);
    EXPECT_EQ(k["dt"].Scalar(), "d");
    ASSERT_EQ(k["data"].size(), 2u);
    EXPECT_DOUBLE_EQ(k["data"][0].as<double>(), 1.5);
    EXPECT_DOUBLE_EQ(k["data"][1].as<double>(), -2.0);
  }
}

TEST(OpenCvStorageTreeTest, AFileThatIsNoMapOfKeysIsRefusedByName) {
  ScratchDir dir;
  EXPECT_IO_ERROR(detail::LoadOpenCvStorageTree(dir.Write("seq.yml", "%YAML:1.0\n---\n- 1\n")),
                  AllOf(HasSubstr("seq.yml"), HasSubstr("top level is not a map")));
  EXPECT_IO_ERROR(detail::LoadOpenCvStorageTree(dir.Path("absent.yml")), HasSubstr("absent.yml"));
  EXPECT_IO_ERROR(detail::LoadOpenCvStorageTree(dir.Write("bad.xml", "<opencv_storage><a></b></opencv_storage>")),
                  AllOf(HasSubstr("bad.xml:1"), HasSubstr("not well-formed XML")));
}

}  // namespace
}  // namespace tcap
