//! How the state enters the feedback: sampled (the theorem's) or continuous.

/// How the state enters the feedback.
///
/// [`Feedback::Sampled`] is the default: it is the mode Theorem 1 covers (for
/// `eps < 1 / gamma` and `eps` small enough). [`Feedback::Continuous`] is what the paper's
/// figures show, but it has no guarantee: the rolling penny `roll = (r cos phi, r sin phi, 1,
/// 0)`, `steer = (0, 0, 0, 1)` with `r = 0.5`, frame `[roll, steer, [roll, steer], [[roll,
/// steer], steer]]`, `gamma = 1`, `eps = 0.1` and automatic frequencies, started at
/// `(0.5, -0.5, 0.5, 0.5)`, grows to `|x| = 43` by `t = 5` under continuous feedback and
/// reaches `1e-9` under sampled feedback (the test `continuous_feedback_has_no_guarantee`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Feedback {
    /// `u = h(t, x(t))`, what the paper's figures show; no convergence guarantee.
    Continuous,
    /// The theorem's pi_eps-solutions: `x` is sampled at `t_j = j eps` and held over the period.
    #[default]
    Sampled,
}
