<testsuite><testcase name="&#99999999999999999999999;"/></testsuite>
