//! A bandwidth-reducing order of the DOFs, for the band solver. Node-ordered shaft DOFs are
//! already banded (half-bandwidth 3), but a flexible disk's plate DOFs are appended after all
//! the nodes (`dofs.rs`) and couple to their node's Z and ψ, which makes the matrix in DOF order
//! as wide as the model. A Cuthill–McKee order (breadth first from DOF 0, the shaft's first Z,
//! neighbours by ascending degree) puts each plate's DOFs next to its node; the narrower of it
//! and the DOF order is kept. Reference: E. Cuthill, J. McKee, "Reducing the bandwidth of sparse
//! symmetric matrices", *Proc. 24th ACM National Conference*, 1969.

use std::collections::VecDeque;

use crate::assembly::Matrix;

/// A permutation of the DOFs and the half-bandwidth of the matrices in it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BandOrder {
    /// The DOF at each position.
    pub order: Vec<usize>,
    /// The position of each DOF.
    pub position: Vec<usize>,
    /// max |position(i) − position(j)| over the nonzero entries (i, j) of any of the matrices.
    pub bandwidth: usize,
}

impl BandOrder {
    /// The order for the union of the sparsity patterns of `matrices` (square, all n × n):
    /// the DOFs i ≠ j coupled by a nonzero (i, j) or (j, i) of any of them. O(nnz log).
    pub fn of(matrices: &[&Matrix]) -> BandOrder {
        BandOrder::from_adjacency(&adjacency(matrices))
    }

    /// The order for the graph of `neighbours` (each DOF's neighbours ascending, symmetric):
    /// Cuthill–McKee or the DOF order, whichever is narrower.
    pub fn from_adjacency(neighbours: &[Vec<usize>]) -> BandOrder {
        let natural = BandOrder::new((0..neighbours.len()).collect(), neighbours);
        let reordered = BandOrder::new(cuthill_mckee(neighbours), neighbours);
        if reordered.bandwidth < natural.bandwidth {
            reordered
        } else {
            natural
        }
    }

    fn new(order: Vec<usize>, neighbours: &[Vec<usize>]) -> BandOrder {
        let mut position = vec![0; order.len()];
        for (p, &dof) in order.iter().enumerate() {
            position[dof] = p;
        }
        let bandwidth = neighbours
            .iter()
            .enumerate()
            .flat_map(|(i, list)| list.iter().map(move |&j| (i, j)))
            .map(|(i, j)| position[i].abs_diff(position[j]))
            .max()
            .unwrap_or(0);
        BandOrder {
            order,
            position,
            bandwidth,
        }
    }
}

/// Each DOF's neighbours, ascending: j ≠ i with a nonzero value at (i, j) or (j, i) of any
/// matrix (a stored zero couples nothing).
fn adjacency(matrices: &[&Matrix]) -> Vec<Vec<usize>> {
    let n = matrices.first().map_or(0, |m| m.nrows());
    let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); n];
    for m in matrices {
        for (i, j, v) in m.entries() {
            if i != j && v != 0.0 {
                neighbours[i].push(j);
                neighbours[j].push(i);
            }
        }
    }
    for list in &mut neighbours {
        list.sort_unstable();
        list.dedup();
    }
    neighbours
}

/// Breadth first from the lowest unvisited DOF (a new start for each disconnected part), each
/// DOF's unvisited neighbours queued by ascending degree, then index.
fn cuthill_mckee(neighbours: &[Vec<usize>]) -> Vec<usize> {
    let n = neighbours.len();
    let mut visited = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut queue = VecDeque::new();
    for start in 0..n {
        if visited[start] {
            continue;
        }
        visited[start] = true;
        queue.push_back(start);
        while let Some(v) = queue.pop_front() {
            order.push(v);
            let mut next: Vec<usize> = neighbours[v].iter().copied().filter(|&w| !visited[w]).collect();
            next.sort_by_key(|&w| (neighbours[w].len(), w));
            for w in next {
                visited[w] = true;
                queue.push_back(w);
            }
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use faer::Mat;

    use super::*;

    /// Goal: a chain stays in its own order, and DOFs appended at the end but coupled to one
    /// DOF in the middle (a flexible disk's plate) move next to it. A 10-DOF tridiagonal chain
    /// plus 3 DOFs coupled to DOF 4 and to each other: bandwidth 12 in DOF order, at most 4
    /// reordered; the permutation is one.
    #[test]
    fn appended_dofs_move_next_to_their_node() {
        let n = 13;
        let mut a = Mat::<f64>::zeros(n, n);
        for i in 0..n {
            a[(i, i)] = 1.0;
        }
        for i in 0..9 {
            a[(i, i + 1)] = 1.0;
            a[(i + 1, i)] = 1.0;
        }
        for p in 10..13 {
            for q in 10..13 {
                a[(p, q)] = 1.0;
            }
            a[(4, p)] = 1.0;
            a[(p, 4)] = 1.0;
        }
        let chain = BandOrder::of(&[&Matrix::from_dense(&a.submatrix(0, 0, 10, 10).to_owned())]);
        assert_eq!((chain.order, chain.bandwidth), ((0..10).collect(), 1));
        let with_plate = BandOrder::of(&[&Matrix::from_dense(&a)]);
        assert!(with_plate.bandwidth <= 4, "bandwidth {}", with_plate.bandwidth);
        let mut sorted = with_plate.order.clone();
        sorted.sort();
        assert_eq!(sorted, (0..n).collect::<Vec<_>>());
        assert!((0..n).all(|d| with_plate.order[with_plate.position[d]] == d));
    }
}
