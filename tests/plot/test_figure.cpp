#include <gtest/gtest.h>
TEST(Plot, Placeholder) {}
