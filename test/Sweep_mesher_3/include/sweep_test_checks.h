// Assertions for the test suite that stay active whatever NDEBUG says.
#ifndef SWEEP_TEST_CHECKS_H
#define SWEEP_TEST_CHECKS_H

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace sweep_test {
inline int& failures() { static int n = 0; return n; }
inline void report(const char* expr, const char* file, int line, const std::string& detail)
{
  std::cerr << file << ":" << line << ": CHECK failed: " << expr;
  if(!detail.empty()) std::cerr << " (" << detail << ")";
  std::cerr << std::endl;
  ++failures();
}
/// Exit status of a test main: non-zero when any check failed.
inline int finish(const char* name)
{
  if(failures() == 0) { std::cout << name << ": all checks passed" << std::endl; return EXIT_SUCCESS; }
  std::cerr << name << ": " << failures() << " check(s) failed" << std::endl;
  return EXIT_FAILURE;
}
} // namespace sweep_test

#define SWEEP_CHECK(cond) \
  do { if(!(cond)) sweep_test::report(#cond, __FILE__, __LINE__, ""); } while(0)
#define SWEEP_CHECK_NEAR(a, b, tol) \
  do { const double sweep_a_ = (a), sweep_b_ = (b); \
       if(!(std::abs(sweep_a_ - sweep_b_) <= (tol))) \
         sweep_test::report(#a " ~ " #b, __FILE__, __LINE__, \
           std::to_string(sweep_a_) + " vs " + std::to_string(sweep_b_) + ", tol " + std::to_string(tol)); \
  } while(0)
#define SWEEP_CHECK_THROWS_WITH(stmt, needle) \
  do { bool sweep_thrown_ = false; std::string sweep_msg_; \
       try { stmt; } catch(const std::exception& e) { sweep_thrown_ = true; sweep_msg_ = e.what(); } \
       if(!sweep_thrown_) sweep_test::report(#stmt " throws", __FILE__, __LINE__, "no exception"); \
       else if(sweep_msg_.find(needle) == std::string::npos) \
         sweep_test::report(#stmt " message contains \"" needle "\"", __FILE__, __LINE__, sweep_msg_); \
  } while(0)

#endif
