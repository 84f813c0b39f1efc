// handloco/io/environment.hpp: a variable's value comes back as the UTF-8 text that was set,
// non-ASCII included (on Windows through the UTF-16 environment); unset is not empty.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "handloco/io/environment.hpp"
#include "handloco/io/utf8_path.hpp"

namespace handloco {
namespace {

// Sets (value given) or removes the variable the platform's own way.
void set_variable(const std::string& name, const char* utf8_value) {
#ifdef _WIN32
  const std::wstring wide_name = path_from_utf8(name).wstring();
  const std::wstring wide_value = utf8_value != nullptr ? path_from_utf8(utf8_value).wstring() : std::wstring();
  ASSERT_EQ(_wputenv_s(wide_name.c_str(), wide_value.c_str()), 0);  // an empty value removes it on Windows
#else
  ASSERT_EQ(utf8_value != nullptr ? ::setenv(name.c_str(), utf8_value, 1) : ::unsetenv(name.c_str()), 0);
#endif
}

TEST(Environment, NonAsciiValuesComeBackAsTheUtf8TextSet) {
  const std::string value = "captures/ünïcødé-手/démo.capture.csv";  // "/": a separator on both platforms
  set_variable("HANDLOCO_TEST_ENVIRONMENT", value.c_str());
  EXPECT_EQ(environment_variable("HANDLOCO_TEST_ENVIRONMENT"), value);
  EXPECT_EQ(path_from_utf8(*environment_variable("HANDLOCO_TEST_ENVIRONMENT")).filename(),
            path_from_utf8("démo.capture.csv"));
}

TEST(Environment, AnUnsetVariableIsNotThere) {
  set_variable("HANDLOCO_TEST_ENVIRONMENT_UNSET", nullptr);
  EXPECT_EQ(environment_variable("HANDLOCO_TEST_ENVIRONMENT_UNSET"), std::nullopt);
}

}  // namespace
}  // namespace handloco
