"""The validation suites: generate a case, run it in polydem and the peer codes, compare."""
