"""The search's tuning constants, in one validated object, and what a plan's stages are
given in all (:func:`plan_budgets`).

Each was measured where its description says (bench/README.md); a plan takes the defaults
unless it is given another :class:`SearchBudget` (``PlanOptions.budget``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from pydantic import BaseModel, ConfigDict, Field

if TYPE_CHECKING:
    from planner.config import PlanConfig


class SearchBudget(BaseModel):
    """How long and how widely each stage of a plan searches."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    lazy_rounds: int = Field(48, ge=1, le=10_000, description=(
        "Solves on a lazy matrix before the pairs not computed are taken as A_inf."))
    lazy_min_seconds: float = Field(5.0, ge=0, description=(
        "Solving time the first lazy rounds may take to find the legs a tour uses even when "
        "the budget is smaller (a budget of one short solve would otherwise leave the bounds "
        "untested). A larger budget bounds their wall time, computing legs included; then "
        "the solver has the computed legs alone."))
    lazy_widen: int = Field(20, ge=0, description=(
        "Near pairs computed around an end of a leg that came out dearer than its bound."))
    lazy_region: int = Field(12, ge=0, description=(
        "Each end's nearest whose pairs across a long leg that came out dearer than its "
        "bound are computed (the other ways between the same two regions)."))
    lazy_slack: float = Field(0.5, ge=0, description=(
        "Seconds a computed leg may exceed its bound before its ends' near pairs are "
        "computed (a leg past a flange by a dummy point or two is not a misleading bound)."))
    lazy_share: float = Field(1 / 32, gt=0, le=1, description=(
        "The share of the sequencing budget of each lazy solve that only finds which "
        "bounded legs a tour would use (the solver has its whole budget once the tour uses "
        "computed legs only)."))
    candidate_share: float = Field(0.25, ge=0, le=1, description=(
        "The share of the orientations stage's progress its candidates' checks report (the "
        "joint search reports the rest)."))
    joint_starts: int = Field(4, ge=1, le=64, description=(
        "Tours on the optimistic matrix the joint search starts from (the solver's runs "
        "differ, and which local optimum a start ends in varies more than the tour of one "
        "solve)."))
    warm_start: bool = Field(True, description=(
        "A cell's later split starts its joint search's first start from the machine's "
        "tour in its previous split (the MPs that left taken out, those that came put in "
        "where they cost least) instead of a solve on the optimistic matrix."))
    ruin_recreate: bool = Field(True, description=(
        "After the joint search's starts, ruin and recreate from the best tour until the "
        "search's budget ends (planner.sequencing.ruin)."))
    ruin_temperature: float = Field(0.3, ge=0, description=(
        "Ruin and recreate's starting temperature after its hot phase, as a multiple of "
        "the median worsening step (0: only cheaper tours are kept). On the example (CLI "
        "defaults), 7 s from the joint search's tour of 1,767 s: 0.3 gave 1,745-1,750 s, "
        "3.0 nothing better than the start."))
    ruin_hot_share: float = Field(0.5, ge=0, le=1, description=(
        "The share of ruin and recreate's time it first anneals at ruin_hot_temperature, "
        "then the rest at ruin_temperature from the best tour of that phase. On 300 DrivAer "
        "side MPs, 7 s from the joint search's tour of 1,727 s, before the stretch moves: "
        "0.3 alone gave 1,694-1,714 s on three seeds of four (1,476 s on the fourth, a "
        "tour sweeping B once), a hot half at 3.0 then 0.3 1,471-1,708 s (two of four "
        "sweeping). With the stretch moves (kept out of the temperature), six seeds: "
        "1,468-1,715 s with the hot half (five under 1,522 s), 1,465-1,721 s without (one "
        "under 1,579 s); the example, three seeds from 1,767 s: 1,742-1,757 s with it, "
        "1,738-1,766 s without."))
    ruin_seeds: int = Field(2, ge=1, le=64, description=(
        "Ruin and recreate searches run at once from the same tour, each with a seed of its "
        "own, at most one per worker; the cheapest tour is kept (with a time budget only). "
        "One search ends in a tour sweeping B once on most seeds, not all: 300 DrivAer side "
        "MPs planned with seeds 0, 1 and 2 gave programs of 1,537.6, 1,546.1 and 1,550.2 s "
        "with two, against 1,517.1, 1,761.6 and 1,918.2 s with one."))
    ruin_hot_temperature: float = Field(3.0, ge=0, description=(
        "Ruin and recreate's hot phase's starting temperature, as a multiple of the median "
        "worsening step (see ruin_hot_share)."))
    joint_budget_share: float = Field(2.0, ge=0, description=(
        "The joint search's whole budget, as a share of the sequencing budget. The "
        "example's 4 starts take about 1.1 times a 10 s budget, so the limit binds only at "
        "scale: at 5,000 MPs one round's local search alone took minutes."))
    joint_solve_share: float = Field(1 / 32, gt=0, le=1, description=(
        "The share of the sequencing budget each of the joint search's solves gets. On the "
        "example's horizontal arm (8 runs each) 4 starts of 0.31 s solves gave tours of "
        "1,579-1,626 s in 11.2 s, 2 starts of 1.25 s solves 1,578-1,631 s in 12.6 s: "
        "starts are worth more than longer solves."))
    polish_budget_share: float = Field(0.5, ge=0, description=(
        "The realised polish's budget, as a share of the sequencing budget: on the example "
        "its rounds take a few seconds; at 5,000 MPs each took tens."))
    polish_rounds: int = Field(3, ge=0, le=100, description=(
        "Rounds of the realised polish: each searches on what the realised legs taught and "
        "realises the tour it finds."))
    insert_tries: int = Field(60, ge=1, description=(
        "Positions tried, cheapest first, when an MP is moved off an unsafe leg."))
    fallback_tries: int = Field(12, ge=1, description=(
        "Places tried for a moved MP in its chosen orientation before it falls back to the "
        "fixed rule's pose (an unsafe place is the dearest to try: every route of its legs "
        "is searched)."))
    moves_per_mp: int = Field(5, ge=1, description=(
        "Times an MP is moved off unsafe legs before it is left out."))
    verify_rounds: int = Field(8, ge=0, le=100, description=(
        "Times the tour is repaired after the verifier finds a contact, before planning "
        "fails."))


DEFAULT_BUDGET = SearchBudget()



@dataclass(frozen=True)
class PlanBudgets:
    """The seconds a plan's stages are given in all: ``per_second`` for each second of its
    time limit, and ``fixed`` whatever the limit (the bounds, the solver comparison)."""

    per_second: float
    fixed: float

    def total(self, time_limit: float) -> float:
        """The seconds given with ``time_limit``."""
        return self.per_second * time_limit + self.fixed

    def most_time_limit(self, seconds: float) -> float:
        """The longest time limit whose budgets fit in ``seconds`` (0 or less: none)."""
        return (seconds - self.fixed) / self.per_second


def plan_budgets(config: PlanConfig, bound_seconds: float, compare_seconds: float | None,
                 compared: int, budget: SearchBudget = DEFAULT_BUDGET) -> PlanBudgets:
    """What a plan's stages are given: the sequencing solve its time limit; with joint
    orientations the joint search ``joint_budget_share`` of it and the realised polish
    ``polish_budget_share``; the bounds ``bound_seconds``; the comparison
    ``compare_seconds`` for each of ``compared`` solvers. A balanced cell plans up to
    ``1 + balance_rounds`` splits one after another, each of them all of that (its two
    arms side by side).

    These are budgets, not a forecast: a small tour's solve or search can end early, and
    the matrix, the legs and the checks come on top.
    """
    joint = config.orientations == "joint"
    per_second = 1.0 + (budget.joint_budget_share + budget.polish_budget_share if joint
                        else 0.0)
    fixed = bound_seconds + (compare_seconds or 0.0) * compared
    cell = config.cell
    splits = 1 + cell.balance_rounds if cell is not None and cell.split == "balanced" else 1
    return PlanBudgets(per_second * splits, fixed * splits)
