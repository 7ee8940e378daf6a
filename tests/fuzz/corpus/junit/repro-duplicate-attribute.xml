<testsuite><testcase name="a" name="b"/><testcase/></testsuite>
