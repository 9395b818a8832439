// Which Host values name the service (service/RequestPolicy.hpp), as a
// property: an address or localhost with the right port always does, a
// name nobody allowed never does, whatever the port and case.
#include <itplan/service/RequestPolicy.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

namespace itplan::service {
namespace {

RC_GTEST_PROP(RequestPolicy, AddressesWithThePortNameTheServiceAndOtherNamesNever, ()) {
  const int port = *rc::gen::inRange(1, 65536);
  const RequestPolicy policy{.port = port, .allowed_names = {"yard.example"}};
  const auto octet = rc::gen::inRange(0, 256);
  const std::string v4 = std::to_string(*octet) + "." + std::to_string(*octet) + "." + std::to_string(*octet) + "." +
                         std::to_string(*octet);
  RC_ASSERT(names_this_service(policy, v4 + ":" + std::to_string(port)));
  RC_ASSERT(names_this_service(policy, "[::1]:" + std::to_string(port)));
  RC_ASSERT(names_this_service(policy, "LocalHost:" + std::to_string(port)));
  const int other = *rc::gen::distinctFrom(rc::gen::inRange(1, 65536), port);
  RC_ASSERT(!names_this_service(policy, v4 + ":" + std::to_string(other)));
  // Any name of letters is the attacker's unless allowed.
  const std::string name = *rc::gen::nonEmpty(rc::gen::container<std::string>(rc::gen::inRange('a', 'z')));
  RC_PRE(name != "localhost");
  RC_ASSERT(!names_this_service(policy, name + ".example:" + std::to_string(port)) ||
            name + ".example" == "yard.example");
  RC_ASSERT(names_this_service(policy, "yard.example:" + std::to_string(port)));
}

TEST(RequestPolicy, ThePortMayBeLeftOutOnlyWhenItIs80) {
  EXPECT_TRUE(names_this_service({.port = 80}, "localhost"));
  EXPECT_FALSE(names_this_service({.port = 8080}, "localhost"));
  EXPECT_FALSE(names_this_service({.port = 8080}, "localhost:"));
  EXPECT_FALSE(names_this_service({.port = 8080}, "localhost:+8080"));
  EXPECT_FALSE(names_this_service({.port = 8080}, "[zz]:8080"));
}

TEST(RequestPolicy, ErrorsAreJsonEvenForBytesThatAreNotUtf8) {
  const Response r = error_response(400, "name", std::string("found \xff\xfe"));
  EXPECT_EQ(r.status, 400);
  EXPECT_NE(r.body.find("\"field\":\"name\""), std::string::npos) << r.body;
  EXPECT_EQ(r.body.find('\xff'), std::string::npos);
}

}  // namespace
}  // namespace itplan::service
