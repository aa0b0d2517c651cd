//! The lag window's smoother maps as a two-stack queue: O(1) amortised
//! composition per step whatever the lag.

use super::*;

/// A smoother map with the time of the point it gives.
#[derive(Debug, Clone)]
pub(super) struct Entry {
    pub(super) t: f64,
    pub(super) map: Affine,
}

/// The maps of the lag window as a two-stack queue: `out` holds the older
/// entries, newest first, each with the composition from itself to the
/// newest of `out`; `inn` the newer entries, oldest first, with their
/// composition in `inn_all`. Pushing and popping cost O(1) amortised.
#[derive(Debug, Clone, Default)]
pub(super) struct Window {
    pub(super) out: Vec<(Entry, Affine)>,
    pub(super) inn: Vec<Entry>,
    pub(super) inn_all: Option<Affine>,
}

impl Window {
    pub(super) fn len(&self) -> usize {
        self.out.len() + self.inn.len()
    }

    pub(super) fn push(&mut self, e: Entry) {
        self.inn_all = Some(match &self.inn_all {
            Some(all) => all.after(&e.map),
            None => e.map.clone(),
        });
        self.inn.push(e);
    }

    pub(super) fn transfer(&mut self) {
        let mut acc: Option<Affine> = None;
        for e in self.inn.drain(..).rev() {
            let all = match &acc {
                Some(a) => e.map.after(a),
                None => e.map.clone(),
            };
            acc = Some(all.clone());
            self.out.push((e, all));
        }
        // out was empty: it now runs newest (index 0) to oldest (last).
        self.inn_all = None;
    }

    pub(super) fn oldest_time(&self) -> Option<f64> {
        self.out
            .last()
            .map(|(e, _)| e.t)
            .or(self.inn.first().map(|e| e.t))
    }

    /// Drops every entry older than `keep_from`; keeps `out` non-empty
    /// when anything is left.
    pub(super) fn pop_before(&mut self, keep_from: f64) {
        while self.oldest_time().is_some_and(|t| t < keep_from) {
            if self.out.is_empty() {
                self.transfer();
            }
            self.out.pop();
        }
        if self.out.is_empty() && !self.inn.is_empty() {
            self.transfer();
        }
    }

    /// Applies the maps of every entry at or after `keep_from` to `z`, the
    /// smoothed state just after the newest entry; returns the result and
    /// the time of the oldest entry applied (None when none is).
    pub(super) fn smooth_back(&self, keep_from: f64, z: State) -> (State, Option<f64>) {
        let mut z = z;
        let mut t = None;
        let all_inn_kept = self.inn.first().is_none_or(|e| e.t >= keep_from);
        if all_inn_kept {
            if let (Some(all), Some(first)) = (&self.inn_all, self.inn.first()) {
                z = all.apply(&z);
                t = Some(first.t);
            }
            // The oldest kept entry of `out`: its composition covers the rest.
            if let Some((e, all)) = self.out.iter().rev().find(|(e, _)| e.t >= keep_from) {
                z = all.apply(&z);
                t = Some(e.t);
            }
        } else {
            // Rare: more than `out` would be dropped; step back one map at a time.
            for e in self.inn.iter().rev().take_while(|e| e.t >= keep_from) {
                z = e.map.apply(&z);
                t = Some(e.t);
            }
        }
        (z, t)
    }

    /// The `i`-th entry from the oldest.
    fn nth_oldest(&self, i: usize) -> Option<&Entry> {
        match self.out.len().checked_sub(i + 1) {
            Some(j) => Some(&self.out[j].0),
            None => self.inn.get(i - self.out.len()),
        }
    }

    /// Steps `z`, the smoothed state at the oldest entry at or after
    /// `keep_from`, back through the entries older than `keep_from`
    /// (newest first) down to the one at time `to`: the same smoother's
    /// state there, or None when no entry is at `to`.
    pub(super) fn back_to(&self, keep_from: f64, to: f64, z: State) -> Option<State> {
        // The entries older than `keep_from` are the oldest few (commit
        // dropped those older than the last point's `keep_from`); `to` is
        // among them. No allocation: this runs every sample.
        let first = (0..self.len()).find(|&i| self.nth_oldest(i).is_some_and(|e| e.t >= to))?;
        if self.nth_oldest(first)?.t != to {
            return None;
        }
        let end = (first..self.len())
            .find(|&i| self.nth_oldest(i).is_none_or(|e| e.t >= keep_from))
            .unwrap_or(self.len());
        Some(
            (first..end)
                .rev()
                .filter_map(|i| self.nth_oldest(i))
                .fold(z, |z, e| e.map.apply(&z)),
        )
    }
}
