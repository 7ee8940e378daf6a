<testsuite><testcase name="ÿþ"/></testsuite>
