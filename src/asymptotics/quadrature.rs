//! The nodes of the periodic trapezoidal quadratures shared by the exact mean acceleration
//! ([`super::exact`]) and the exact steady motion ([`super::steady`]).

use std::f64::consts::TAU;

/// (sin t_j, cos t_j) for j < n.
pub(crate) type NodeTable = std::rc::Rc<Vec<(f64, f64)>>;

/// The node table of size n (t_j = 2 pi j / n), computed once per size and thread.
pub(crate) fn nodes(n: usize) -> NodeTable {
    use std::cell::RefCell;
    use std::collections::HashMap;
    thread_local! {
        static NODES: RefCell<HashMap<usize, NodeTable>> = RefCell::new(HashMap::new());
    }
    NODES.with(|cache| {
        cache
            .borrow_mut()
            .entry(n)
            .or_insert_with(|| {
                std::rc::Rc::new(
                    (0..n)
                        .map(|j| crate::model::sin_cos(TAU * j as f64 / n as f64))
                        .collect(),
                )
            })
            .clone()
    })
}
