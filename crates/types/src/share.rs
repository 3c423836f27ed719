//! How much the tie between two legs of a survey program shares
//! (docs/model.md#survey-legs): a plain value, read from the well file and given to the
//! error-model engine.

/// How much the tie between a leg and the leg above shares (ISCWSA's side-track clearance
/// practice, 2022): which error terms carry on as one error across it, and which restart as
/// a new, independent draw. Random terms are independent at every station whatever the
/// share.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Share {
    /// Nothing is shared: every systematic, well and global term restarts (legs surveyed
    /// years apart, or against another geomagnetic model).
    AllIndependent,
    /// Well and global terms (the geomagnetic reference among them) carry on; the sensor's
    /// systematic terms restart (a new run or a new tool).
    #[default]
    GlobalsShared,
    /// Nothing restarts: the systematic terms carry on too.
    GlobalsAndSystematicShared,
}

impl Share {
    /// Every share, in the order of the well file's documentation.
    pub const ALL: [Share; 3] = [
        Share::AllIndependent,
        Share::GlobalsShared,
        Share::GlobalsAndSystematicShared,
    ];

    /// The name in the well file: `all_independent`, `globals_shared`,
    /// `globals_and_systematic_shared`.
    pub fn name(self) -> &'static str {
        match self {
            Share::AllIndependent => "all_independent",
            Share::GlobalsShared => "globals_shared",
            Share::GlobalsAndSystematicShared => "globals_and_systematic_shared",
        }
    }

    /// The share a name gives ([`Share::name`]), `None` for any other text.
    pub fn parse(text: &str) -> Option<Self> {
        Share::ALL.into_iter().find(|s| s.name() == text)
    }
}
