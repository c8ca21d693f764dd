# One executable per tool.
