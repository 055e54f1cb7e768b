"""The paper's experiments as commands (issues 4, 6, 7).

Not built yet: this layer is planned, see the issue named above.
"""
