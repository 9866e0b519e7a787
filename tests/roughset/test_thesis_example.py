"""The worked example of section 3.3.3.4 (Tables 3.3.14-3.3.23, eqs. 3.9-3.18), checked from the data."""

from __future__ import annotations

from itertools import combinations

import numpy as np
import pytest

from app.roughset import (
    approximate,
    class_approximations,
    decision_reducts,
    discernibility_function,
    discernibility_matrix,
    elementary_sets,
    induce_rules,
    reducts,
)
from tests.roughset import brute
from tests.roughset.thesis_data import D, X, a, o


def as_sets(blocks) -> set[frozenset[int]]:
    return {frozenset(int(i) for i in b) for b in blocks}


def test_elementary_sets_over_A_match_table_3_3_15():
    assert as_sets(elementary_sets(X)) == {frozenset(s) for s in
                                          (o(3, 8, 10), o(4, 7), o(2, 6), o(1), o(5), o(9))}


def test_elementary_sets_over_B_are_three_not_the_five_of_table_3_3_16():
    # Table 3.3.16 swaps a9 of {o2, o6} and {o4, o7}; from Table 3.3.14, o1/o2/o6 share a9 = 1.
    got = as_sets(elementary_sets(X, a(1, 2, 3, 9)))
    assert got == {frozenset(o(1, 2, 6)), frozenset(o(3, 5, 8, 10)), frozenset(o(4, 7, 9))}
    assert got == as_sets(brute.partition(X, a(1, 2, 3, 9)))


def test_approximation_example_of_eq_3_11():
    approx = approximate(X, sorted(o(2, 3, 4, 6, 7)))
    assert set(approx.lower.tolist()) == o(2, 4, 6, 7)
    assert set(approx.upper.tolist()) == o(2, 3, 4, 6, 7, 8, 10)
    assert set(approx.boundary.tolist()) == o(3, 8, 10)
    assert approx.accuracy == pytest.approx(4 / 7)  # eq. 3.12


def test_discernibility_matrix_cells_from_the_data():
    matrix = discernibility_matrix(X)
    for i, si in enumerate(matrix.sets):
        for j, sj in enumerate(matrix.sets):
            x, z = X[si[0]], X[sj[0]]
            assert matrix.cell(i, j) == tuple(int(k) for k in np.flatnonzero(x != z))


def test_discernibility_matrix_corrects_the_thesis_cells():
    matrix = discernibility_matrix(X)
    index = {frozenset(int(i) for i in s): k for k, s in enumerate(matrix.sets)}

    def cell(p, q):
        return matrix.cell(index[frozenset(p)], index[frozenset(q)])

    assert cell(o(4, 7), o(9)) == a(4, 8)  # thesis S2/S6: a8, a10
    assert cell(o(2, 6), o(1)) == a(4, 6)  # thesis S3/S4: a4
    assert cell(o(3, 8, 10), o(2, 6)) == a(1, 2, 3, 4, 6, 8, 9, 10)  # thesis prints a1 for a10
    assert cell(o(3, 8, 10), o(5)) == a(4, 7, 8)  # right in the thesis


def test_discernibility_function_is_the_absorbed_cnf():
    clauses = discernibility_function(X)
    assert sorted(clauses) == sorted([a(4, 6), a(4, 8), a(4, 5, 7, 9), a(5, 6, 7, 8, 9),
                                      a(1, 2, 3, 5, 7, 8, 9, 10)])
    # Absorbed: no clause contains another.
    assert not any(set(p) < set(q) for p in clauses for q in clauses)


def test_reducts_are_exactly_the_brute_force_minimal_subsets():
    result = reducts(X)
    assert result.method == "exact"
    expected = brute.ind_reducts(X)
    assert sorted(result.reducts) == sorted(expected)
    full = brute.partition(X, range(10))
    for reduct in result.reducts:
        assert brute.same_partition(X, reduct, full)
        for smaller in combinations(reduct, len(reduct) - 1):
            assert not brute.same_partition(X, smaller, full)


def test_thesis_reducts_preserve_ind_but_are_not_minimal():
    full = brute.partition(X, range(10))
    found = set(reducts(X).reducts)
    for thesis in (a(4, 7, 8), a(4, 7, 9), a(4, 7, 10)):
        assert brute.same_partition(X, thesis, full)
        assert thesis not in found
        assert brute.same_partition(X, a(4, 7), full)  # a proper subset of each already suffices
    assert {a(4, 5), a(4, 7), a(4, 8), a(4, 9)} <= found


def test_core_is_empty_and_is_the_intersection_of_reducts():
    result = reducts(X)
    assert result.core == ()
    assert set.intersection(*(set(r) for r in result.reducts)) == set()


def test_decision_reducts_preserve_the_positive_region():
    result = decision_reducts(X, D)
    assert sorted(result.reducts) == sorted(brute.pos_reducts(X, D))
    assert a(9) in result.reducts  # a9 alone determines D in Table 3.3.14


def test_table_3_3_17_elementary_set_counts():
    def count(removed):
        return len(elementary_sets(X, [k for k in range(10) if k not in removed]))

    assert [count(a(k)) for k in range(1, 11)] == [6] * 10
    assert count(a(1, 2)) == 6 and count(a(4, 6)) == 5 and count(a(4, 8)) == 5
    assert count(a(1, 2, 3)) == 6 and count(a(4, 7, 8)) == 4 and count(a(4, 6, 8)) == 4


def test_table_3_3_20_and_3_3_21_class_accuracy():
    for attrs in (a(4, 7, 8), a(7, 8), a(4, 8), a(4, 7)):
        rows = class_approximations(X, D, attrs)
        assert [r.accuracy for r in rows] == [1.0, 1.0, 1.0]  # Table 3.3.21's 0.4 / 0.25 do not hold
    rows = class_approximations(X, D, a(4, 7, 8))
    sizes = {r.decision: (r.objects.size, r.lower.size, r.upper.size) for r in rows}
    assert sizes == {1: (3, 3, 3), 2: (3, 3, 3), 3: (4, 4, 4)}


def test_minimal_rules_of_criminal_1_over_a4_a7_a10():
    rules = induce_rules(X, D, a(4, 7, 10))
    mine = [r for r in rules.as_dicts() if r["decision"] == 1]
    assert sorted(tuple(sorted(r["conditions"].items())) for r in mine) == [
        (("a10", 1), ("a4", 4)),
        (("a7", 2),),
    ]
    assert {(c, d) for c, d in brute.minimal_rules(X, D, a(4, 7, 10))} == {
        (tuple(sorted((int(k[1:]) - 1, v) for k, v in r["conditions"].items())), r["decision"])
        for r in rules.as_dicts()
    }


@pytest.mark.parametrize("conditions, support, strength, certainty, coverage", [
    ({3: 2, 6: 2}, 2, 0.2, 1.0, 2 / 3),  # (a4 = 2) ^ (a7 = 2) => 1
    ({9: 1, 6: 2}, 3, 0.3, 1.0, 1.0),  # (a10 = 1) ^ (a7 = 2) => 1
    ({3: 4, 9: 1}, 1, 0.1, 1.0, 1 / 3),  # (a4 = 4) ^ (a10 = 1) => 1
    ({6: 2}, 3, 0.3, 1.0, 1.0),  # (a7 = 2) => 1
])
def test_table_3_3_23_measures(conditions, support, strength, certainty, coverage):
    got_support, matches, class_size, n = brute.rule_measures(X, D, conditions, 1)
    assert (got_support, got_support / n, got_support / matches, got_support / class_size) == pytest.approx(
        (support, strength, certainty, coverage))
    # The engine reports the same measures for the rules it keeps.
    rules = induce_rules(X, D, sorted(conditions), minimal=False)
    for r in rules.as_dicts():
        if r["decision"] == 1 and {int(k[1:]) - 1: v for k, v in r["conditions"].items()} == conditions:
            assert (r["support"], r["strength"], r["certainty"], r["coverage"]) == pytest.approx(
                (support, strength, certainty, coverage))
            break
    else:
        pytest.fail("the elementary rule over these attributes is missing")
