<testsuite><testcase name="a"/><testcase name="a"/></testsuite>
