//! The orders of a system: which connection initialisation propagates first, which instance
//! Gauss-Seidel steps first, and the algebraic loops that admit no order.
//!
//! An output depends directly on an input when the input is in the output's `dependencies` in
//! the ModelStructure, or when the attribute is absent (FMI 2.0 then allows any dependency).
//! Connection `b` must follow connection `a` when `a` sets an input that `b`'s source output
//! depends on directly. A cycle of such precedences is an algebraic loop: no fixed-step
//! exchange order gives every input its current value.
use crate::fmu::{Causality, ModelDescription};

use super::Connection;

/// Whether output `output` of `md` depends directly on input `input` (variable indices).
pub fn depends(md: &ModelDescription, output: usize, input: usize) -> bool {
    if md.variables.get(input).map(|v| v.causality) != Some(Causality::Input) {
        return false;
    }
    match md.outputs.iter().position(|&o| o == output) {
        // An output missing from ModelStructure: nothing is declared, so anything is possible.
        None => true,
        Some(k) => md.output_dependencies[k].as_ref().is_none_or(|d| d.contains(&input)),
    }
}

/// Orders `0..n` so that `before(a, b)` puts `a` ahead of `b`, ties in index order (Kahn's
/// algorithm). Returns the order and the cycles found, each as its elements in precedence order;
/// a cycle is broken by dropping the precedence of its last element over its first.
pub fn order(n: usize, before: impl Fn(usize, usize) -> bool) -> (Vec<usize>, Vec<Vec<usize>>) {
    let mut placed = vec![false; n];
    let mut out = Vec::with_capacity(n);
    let mut cycles = Vec::new();
    // Precedences that a broken cycle no longer imposes: (a, b) with a placed as if before b.
    let mut ignored: Vec<(usize, usize)> = Vec::new();
    while out.len() < n {
        let ready =
            (0..n).find(|&b| !placed[b] && (0..n).all(|a| placed[a] || !before(a, b) || ignored.contains(&(a, b))));
        match ready {
            Some(b) => {
                placed[b] = true;
                out.push(b);
            }
            None => {
                let cycle = find_cycle(n, &placed, &before, &ignored);
                let last = *cycle.last().expect("a stuck order has a cycle");
                let first = cycle[0];
                ignored.push((last, first));
                cycles.push(cycle);
            }
        }
    }
    (out, cycles)
}

/// A cycle among the unplaced elements: follows, from the first unplaced element, a chain of
/// unplaced predecessors until an element repeats; returns it in precedence order.
fn find_cycle(
    n: usize,
    placed: &[bool],
    before: &impl Fn(usize, usize) -> bool,
    ignored: &[(usize, usize)],
) -> Vec<usize> {
    let start = (0..n).find(|&i| !placed[i]).expect("an unplaced element");
    let mut chain = vec![start];
    loop {
        let b = *chain.last().expect("non-empty");
        let a = (0..n)
            .find(|&a| !placed[a] && before(a, b) && !ignored.contains(&(a, b)))
            .expect("an unplaced element that is not ready has an unplaced predecessor");
        if let Some(pos) = chain.iter().position(|&c| c == a) {
            let mut cycle: Vec<usize> = chain[pos..].to_vec();
            cycle.reverse(); // predecessors were followed backwards
            return cycle;
        }
        chain.push(a);
    }
}

/// The instances in dependency order: an instance after the instances that feed it, a cycle of
/// instances (allowed: it passes through an output without direct feedthrough, or a broken
/// loop) entered at its first-declared instance.
pub fn instance_order(n: usize, connections: &[Connection]) -> Vec<usize> {
    let feeds = |a: usize, b: usize| a != b && connections.iter().any(|c| c.from.instance == a && c.to.instance == b);
    let mut placed = vec![false; n];
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let ready = (0..n).find(|&b| !placed[b] && (0..n).all(|a| placed[a] || !feeds(a, b)));
        // Stuck: every instance left is fed by another one left; the cycle is entered at the
        // first-declared of them.
        let b = ready.or_else(|| (0..n).find(|&b| !placed[b])).expect("an instance is left");
        placed[b] = true;
        out.push(b);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chain_is_ordered_and_ties_keep_index_order() {
        // 2 before 0, 0 before 1; 3 is free.
        let before = |a: usize, b: usize| (a, b) == (2, 0) || (a, b) == (0, 1);
        let (o, cycles) = order(4, before);
        assert_eq!(o, vec![2, 0, 1, 3]);
        assert!(cycles.is_empty());
    }

    #[test]
    fn a_cycle_is_reported_in_precedence_order_and_broken_once() {
        // 0 -> 1 -> 2 -> 0, and 3 after 2.
        let before = |a: usize, b: usize| matches!((a, b), (0, 1) | (1, 2) | (2, 0) | (2, 3));
        let (o, cycles) = order(4, before);
        assert_eq!(cycles.len(), 1);
        let c = &cycles[0];
        assert_eq!(c.len(), 3);
        // Each element precedes the next, and the last the first.
        for w in 0..3 {
            assert!(before(c[w], c[(w + 1) % 3]), "{c:?}");
        }
        assert_eq!(o.len(), 4);
        let pos = |x| o.iter().position(|&y| y == x).unwrap();
        assert!(pos(2) < pos(3));
        // The broken precedence is the only one the order violates.
        let violated: Vec<(usize, usize)> =
            [(0, 1), (1, 2), (2, 0)].into_iter().filter(|&(a, b)| pos(a) > pos(b)).collect();
        assert_eq!(violated, vec![(c[2], c[0])]);
    }

    #[test]
    fn instances_follow_their_sources_and_a_cycle_is_entered_at_its_first_declared() {
        use super::super::{Connection, Port};
        let port = |instance: usize| Port { instance, value_reference: 0, variable: 0, name: String::new() };
        let c = |a: usize, b: usize| Connection { from: port(a), to: port(b), var_type: crate::fmu::VarType::Real };
        // 2 feeds 0; 0 and 1 feed each other: 2 first, then the cycle from 0.
        assert_eq!(instance_order(3, &[c(2, 0), c(0, 1), c(1, 0)]), vec![2, 0, 1]);
        // A plant (0) and its ocean (1) feeding each other: the plant, declared first, steps first.
        assert_eq!(instance_order(2, &[c(0, 1), c(1, 0)]), vec![0, 1]);
        assert_eq!(instance_order(2, &[c(1, 0), c(0, 1)]), vec![0, 1]);
        // A self-connection orders nothing.
        assert_eq!(instance_order(2, &[c(1, 1), c(1, 0)]), vec![1, 0]);
    }

    #[test]
    fn a_self_loop_is_a_cycle_of_one() {
        let (o, cycles) = order(2, |a, b| a == 1 && b == 1);
        assert_eq!(cycles, vec![vec![1]]);
        assert_eq!(o, vec![0, 1]);
    }
}
