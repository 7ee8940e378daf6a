<testsuite><testcase name="&#1114112;"/><testcase name="&#xD800;"/></testsuite>
