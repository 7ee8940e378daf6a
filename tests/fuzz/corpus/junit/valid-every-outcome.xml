<?xml version="1.0" encoding="UTF-8"?>
<!-- a failure, an error, CTest's status="fail", a skip, a disabled test, entities and CDATA -->
<testsuites name="all">
  <testsuite name="imsmc" tests="7">
    <testcase name="Suite.Passes" classname="Suite" status="run"><system-out><![CDATA[<ok> & done]]></system-out></testcase>
    <testcase name='Scenarios/Paper1Step.X/&quot;paper1-discrete&quot;' status="run"/>
    <testcase name="Suite.Fails"><failure message="expected &lt;1&gt; got &#x32;"/></testcase>
    <testcase name="Suite.Errors"><error message="crash"/></testcase>
    <testcase name="Cores/A.B/x  # GetParam() = (4-byte object &lt;00-00&gt;, true)" status="fail"/>
    <testcase name="Suite.Skipped" status="notrun"><skipped message="SKIP_RETURN_CODE=77"/></testcase>
    <testcase name="Suite.Disabled" status="disabled"><system-out>Disabled</system-out></testcase>
  </testsuite>
</testsuites>
