"""Agreement of the DWA core with reference outputs recorded from the ROS DWA planner.

cases: reading a JSON-lines reference file (the format of fixtures/dwa_reference/cases.jsonl) and
setting up a ``dwa_core`` planner for a case; compare: the comparison rules and the check of one
case; cli: the ``check_dwa_reference`` command. The tests and the DWA benchmark use the same code.
"""
