# The registry of claims (configs/claims.csv), for the Makefile and the scripts
# that walk the claims (scripts/verify, scripts/plan-all); POSIX sh, sourced.
# Its first columns (claim, target, sweep, figure) are never quoted, so a
# comma splits them.

# sweep_claim_rows FILE: CLAIM:TARGET:FIGURE of each claim with a sweep of its
# own, one per line, in the registry's order (FIGURE empty where it has none).
sweep_claim_rows() {
  awk -F, '$1 ~ /^[a-z0-9_]+$/ && $1 != "claim" && $3 != "" { print $1 ":" $2 ":" $4 }' "$1"
}

# sweep_claims FILE: the same claims, by name alone.
sweep_claims() {
  sweep_claim_rows "$1" | cut -d: -f1
}

# derived_claim_rows FILE: CLAIM:TARGET of each claim judged from other claims'
# points (an empty sweep), in the registry's order; its driver takes --root.
derived_claim_rows() {
  awk -F, '$1 ~ /^[a-z0-9_]+$/ && $1 != "claim" && $3 == "" { print $1 ":" $2 }' "$1"
}

# derived_claims FILE: the same claims, by name alone.
derived_claims() {
  derived_claim_rows "$1" | cut -d: -f1
}
