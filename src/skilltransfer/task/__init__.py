"""Task-level transfer:
plans, plan validation against the state graph, LLM and offline planners (issue 4).

Not built yet: this layer is planned, see the issue named above.
"""
