<testsuite><testcase name="a"></testsuite></testcase>
