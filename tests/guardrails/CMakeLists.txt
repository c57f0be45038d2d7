# Tests of guardrails.
