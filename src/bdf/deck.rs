//! The deck: every card read, typed and indexed, with the executive and case control.

use std::collections::HashMap;

use super::cards::constraint::{SetAdd, Spc, Spc1, Suport};
use super::cards::coord::{Cord1, Cord2};
use super::cards::dynamic::{Eigr, Eigrl};
use super::cards::general::Genel;
use super::cards::grid::{Grdset, Grid, Spoint};
use super::cards::line::{BarOr, Cbar, Cbeam, Conrod, Crod, Pbar, Pbarl, Pbeam, Pbeaml, Prod};
use super::cards::load::{Grav, LoadCombination, Pload4, PointLoad, Sload};
use super::cards::mass::{Cmass2, Conm1, Conm2};
use super::cards::material::{Mat1, Mat2, Mat8};
use super::cards::param::Param;
use super::cards::rigid::{Mpc, Rbar, Rbe2, Rbe3};
use super::cards::shell::{Cquad4, Cshear, Ctria3, Pcomp, Pshear, Pshell};
use super::cards::spring::{Cbush, Celas1, Celas2, Pbush, Pelas};
use super::cards::{Card, FieldError, Fields};
use super::case_control::CaseControl;
use super::diagnostics::{Diagnostic, Location};
use super::exec::ExecControl;
use super::frames::Frames;
use super::lexer::RawCard;
use super::table::Table;

/// Calls `$m!(...)` with the name of every card table of [`Deck`] (the singletons GRDSET,
/// BAROR and BEAMOR apart), so that merging, writing and comparing decks cannot forget one.
#[macro_export]
macro_rules! for_each_card_table {
    ($m:ident) => {
        $m!(
            params,
            grids,
            spoint,
            cord1,
            cord2,
            cquad4,
            ctria3,
            cshear,
            cbar,
            cbeam,
            crod,
            conrod,
            celas1,
            celas2,
            cbush,
            genel,
            conm1,
            conm2,
            cmass2,
            pshell,
            pcomp,
            pshear,
            pbar,
            pbarl,
            pbeam,
            pbeaml,
            prod,
            pelas,
            pbush,
            mat1,
            mat2,
            mat8,
            rbe2,
            rbe3,
            rbar,
            mpc,
            spc,
            spc1,
            set_add,
            suport,
            point_loads,
            sload,
            load_combinations,
            pload4,
            grav,
            eigrl,
            eigr,
            unsupported
        )
    };
}

/// A card this reader keeps as text: aero cards, DMIG, MONPNT1 and the rest.
#[derive(Clone, Debug, PartialEq)]
pub struct UnsupportedCard {
    pub name: String,
    pub fields: Vec<String>,
}

/// Every card of a deck, typed; references are checked by [`super::xref`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Deck {
    /// The files the deck was read from, so that later stages can say where a card is.
    pub files: super::diagnostics::SourceFiles,
    pub exec: ExecControl,
    pub case: CaseControl,

    pub grdset: Option<Grdset>,
    pub grids: Table<Grid>,
    /// SPOINT cards as read; [`Deck::scalar_points`] is their sorted union (after xref).
    pub spoint: Table<Spoint>,
    pub scalar_points: Vec<u32>,
    pub cord1: Table<Cord1>,
    pub cord2: Table<Cord2>,

    pub cquad4: Table<Cquad4>,
    pub ctria3: Table<Ctria3>,
    pub cshear: Table<Cshear>,
    pub cbar: Table<Cbar>,
    pub cbeam: Table<Cbeam>,
    pub crod: Table<Crod>,
    pub conrod: Table<Conrod>,
    pub celas1: Table<Celas1>,
    pub celas2: Table<Celas2>,
    pub cbush: Table<Cbush>,
    pub genel: Table<Genel>,
    pub conm1: Table<Conm1>,
    pub conm2: Table<Conm2>,
    pub cmass2: Table<Cmass2>,
    pub baror: Option<BarOr>,
    pub beamor: Option<BarOr>,

    pub pshell: Table<Pshell>,
    pub pcomp: Table<Pcomp>,
    pub pshear: Table<Pshear>,
    pub pbar: Table<Pbar>,
    pub pbarl: Table<Pbarl>,
    pub pbeam: Table<Pbeam>,
    pub pbeaml: Table<Pbeaml>,
    pub prod: Table<Prod>,
    pub pelas: Table<Pelas>,
    pub pbush: Table<Pbush>,

    pub mat1: Table<Mat1>,
    pub mat2: Table<Mat2>,
    pub mat8: Table<Mat8>,

    pub rbe2: Table<Rbe2>,
    pub rbe3: Table<Rbe3>,
    pub rbar: Table<Rbar>,
    pub mpc: Table<Mpc>,

    pub spc: Table<Spc>,
    pub spc1: Table<Spc1>,
    /// SPCADD and MPCADD.
    pub set_add: Table<SetAdd>,
    /// SUPORT and SUPORT1.
    pub suport: Table<Suport>,

    /// FORCE and MOMENT.
    pub point_loads: Table<PointLoad>,
    pub sload: Table<Sload>,
    pub load_combinations: Table<LoadCombination>,
    pub pload4: Table<Pload4>,
    pub grav: Table<Grav>,

    pub eigrl: Table<Eigrl>,
    pub eigr: Table<Eigr>,
    pub params: Table<Param>,

    pub unsupported: Table<UnsupportedCard>,

    /// Resolved coordinate systems and grid positions in the basic system (after xref).
    pub frames: Frames,
}

/// A card a deck may hold once (GRDSET, BAROR, BEAMOR): a second one is an error.
fn merge_one<T>(mine: &mut Option<T>, theirs: Option<T>, name: &str, diags: &mut Vec<Diagnostic>) {
    if let Some(t) = theirs {
        if mine.is_some() {
            diags.push(Diagnostic::error(None, name, "a deck may hold only one"));
        }
        *mine = Some(t);
    }
}

/// Cards read, by name, counted as they stand in the files (`GRID*` counts as GRID).
pub type CardCounts = HashMap<String, usize>;

fn field_diag(card: &RawCard, e: FieldError) -> Diagnostic {
    let id = crate::bdf::field::parse_int(card.field(1));
    let d = Diagnostic::error(
        Some(Location {
            file: card.loc.file,
            line: card.line_of(e.index),
        }),
        card.name.clone(),
        e.message,
    );
    match id {
        Some(id) => d.with_id(id),
        None => d,
    }
}

/// Data beyond every field a card defines, which its parser did not read: a warning naming
/// the field and its line (an error under --strict), never dropped silently.
fn unread_fields(f: &Fields, diags: &mut Vec<Diagnostic>) {
    let Some(i) = f.first_unread() else {
        return;
    };
    let card = f.card;
    let d = Diagnostic::warning(
        Some(Location {
            file: card.loc.file,
            line: card.line_of(i),
        }),
        card.name.clone(),
        format!(
            "'{}' lies beyond the fields a {} holds and is not read (a continuation or an extra field by mistake?)",
            card.field(i),
            card.name
        ),
    )
    .strict();
    diags.push(match crate::bdf::field::parse_int(card.field(1)) {
        Some(id) => d.with_id(id),
        None => d,
    });
}

impl Deck {
    /// Types one raw card into its table. Unknown cards are kept as text.
    pub fn add(&mut self, card: &RawCard, diags: &mut Vec<Diagnostic>) {
        let f = Fields::new(card);
        let loc = card.loc;
        macro_rules! put {
            ($table:ident, $ty:ty) => {
                match <$ty>::parse(&f) {
                    Ok(v) => {
                        self.$table.push(v, loc);
                        unread_fields(&f, diags);
                    }
                    Err(e) => diags.push(field_diag(card, e)),
                }
            };
        }
        macro_rules! put_all {
            ($table:ident, $parse:expr) => {
                match $parse(&f) {
                    Ok(vs) => {
                        for v in vs {
                            self.$table.push(v, loc)
                        }
                        unread_fields(&f, diags);
                    }
                    Err(e) => diags.push(field_diag(card, e)),
                }
            };
        }
        match card.name.as_str() {
            "GRID" => put!(grids, Grid),
            "GRDSET" => match Grdset::parse(&f) {
                Ok(v) => {
                    if self.grdset.is_some() {
                        diags.push(Diagnostic::error(
                            Some(loc),
                            "GRDSET",
                            "a deck may hold only one GRDSET",
                        ));
                    }
                    self.grdset = Some(v);
                }
                Err(e) => diags.push(field_diag(card, e)),
            },
            "CORD1R" | "CORD1C" | "CORD1S" => put_all!(cord1, Cord1::parse_all),
            "CORD2R" | "CORD2C" | "CORD2S" => put!(cord2, Cord2),
            "CQUAD4" => put!(cquad4, Cquad4),
            "CTRIA3" => put!(ctria3, Ctria3),
            "CSHEAR" => put!(cshear, Cshear),
            "CBAR" => put!(cbar, Cbar),
            "CBEAM" => put!(cbeam, Cbeam),
            "CROD" => put!(crod, Crod),
            "CONROD" => put!(conrod, Conrod),
            "CELAS1" => put!(celas1, Celas1),
            "CELAS2" => put!(celas2, Celas2),
            "CBUSH" => put!(cbush, Cbush),
            "GENEL" => put!(genel, Genel),
            "CONM1" => put!(conm1, Conm1),
            "CONM2" => put!(conm2, Conm2),
            "CMASS2" => put!(cmass2, Cmass2),
            "BAROR" | "BEAMOR" => match BarOr::parse(&f) {
                Ok(v) => {
                    let slot = if v.beam {
                        &mut self.beamor
                    } else {
                        &mut self.baror
                    };
                    if slot.is_some() {
                        diags.push(Diagnostic::error(
                            Some(loc),
                            card.name.clone(),
                            "a deck may hold only one",
                        ));
                    }
                    *slot = Some(v);
                }
                Err(e) => diags.push(field_diag(card, e)),
            },
            "PSHELL" => put!(pshell, Pshell),
            "PCOMP" => put!(pcomp, Pcomp),
            "PSHEAR" => put!(pshear, Pshear),
            "PBAR" => put!(pbar, Pbar),
            "PBARL" => put!(pbarl, Pbarl),
            "PBEAM" => put!(pbeam, Pbeam),
            "PBEAML" => put!(pbeaml, Pbeaml),
            "PROD" => put!(prod, Prod),
            "PELAS" => put_all!(pelas, Pelas::parse_all),
            "PBUSH" => put!(pbush, Pbush),
            "MAT1" => put!(mat1, Mat1),
            "MAT2" => put!(mat2, Mat2),
            "MAT8" => put!(mat8, Mat8),
            "RBE2" => put!(rbe2, Rbe2),
            "RBE3" => put!(rbe3, Rbe3),
            "RBAR" => put!(rbar, Rbar),
            "MPC" => put!(mpc, Mpc),
            "SPC" => put!(spc, Spc),
            "SPC1" => put!(spc1, Spc1),
            "SPCADD" | "MPCADD" => put!(set_add, SetAdd),
            "SUPORT" | "SUPORT1" => put!(suport, Suport),
            "FORCE" | "MOMENT" => put!(point_loads, PointLoad),
            "SLOAD" => put!(sload, Sload),
            "SPOINT" => put!(spoint, Spoint),
            "LOAD" => put!(load_combinations, LoadCombination),
            "PLOAD4" => put!(pload4, Pload4),
            "GRAV" => put!(grav, Grav),
            "EIGRL" => put!(eigrl, Eigrl),
            "EIGR" => put!(eigr, Eigr),
            "PARAM" => put!(params, Param),
            _ => self.unsupported.push(
                UnsupportedCard {
                    name: card.name.clone(),
                    fields: card.fields().skip(1).map(str::to_string).collect(),
                },
                loc,
            ),
        }
    }

    /// Reserves room for cards about to be read, by card name (from a first pass).
    pub fn reserve(&mut self, counts: &[(&str, usize)]) {
        for &(name, n) in counts {
            match name {
                "GRID" => self.grids.reserve(n),
                "CQUAD4" => self.cquad4.reserve(n),
                "CTRIA3" => self.ctria3.reserve(n),
                "CBAR" => self.cbar.reserve(n),
                "CBEAM" => self.cbeam.reserve(n),
                "CROD" => self.crod.reserve(n),
                "CONM2" => self.conm2.reserve(n),
                "PLOAD4" => self.pload4.reserve(n),
                _ => {}
            }
        }
    }

    /// Appends the bulk-data cards of `other`, read from text that follows this deck's.
    pub fn merge(&mut self, mut other: Deck, diags: &mut Vec<Diagnostic>) {
        macro_rules! append {
            ($($t:ident),* $(,)?) => { $( self.$t.append(&mut other.$t); )* };
        }
        crate::for_each_card_table!(append);
        merge_one(&mut self.grdset, other.grdset, "GRDSET", diags);
        merge_one(&mut self.baror, other.baror, "BAROR", diags);
        merge_one(&mut self.beamor, other.beamor, "BEAMOR", diags);
    }

    /// A PARAM by name (the last one given wins, as in NASTRAN).
    pub fn param(&self, name: &str) -> Option<&Param> {
        self.params.items.iter().rev().find(|p| p.name == name)
    }

    /// PARAM WTMASS, which scales every mass the deck forms (default 1.0).
    pub fn wtmass(&self) -> f64 {
        self.param("WTMASS").and_then(Param::real).unwrap_or(1.0)
    }

    /// Index of grid `id` (the tables are sorted by id after cross-referencing). Most decks
    /// number their grids in runs without gaps, so the index the id would have in such a run
    /// is tried first, and only a miss searches.
    pub fn grid_index(&self, id: u32) -> Option<usize> {
        let g = &self.grids.items;
        let guess = g.first().map(|f| id.wrapping_sub(f.id) as usize)?;
        if g.get(guess).is_some_and(|x| x.id == id) {
            return Some(guess);
        }
        self.grids.find(id, |g| g.id)
    }

    /// Index of scalar point `id` among [`Deck::scalar_points`].
    pub fn scalar_index(&self, id: u32) -> Option<usize> {
        self.scalar_points.binary_search(&id).ok()
    }
}

#[cfg(test)]
mod tests {
    use crate::bdf::{read_deck_text, ReadOptions};
    use std::path::Path;

    /// Grid ids in runs with gaps, and out of order in the file: each found at its sorted
    /// index, and ids between the runs or beyond them not found.
    #[test]
    fn grids_are_found_by_id_across_gaps() {
        let text = "BEGIN BULK\nGRID,11,,1.,0.,0.\nGRID,1,,0.,0.,0.\nGRID,2,,0.,1.,0.\nGRID,3,,0.,2.,0.\nGRID,10,,1.,1.,0.\nGRID,20,,2.,0.,0.\nENDDATA\n";
        let r = read_deck_text(text, "g.bdf", Path::new("."), &ReadOptions::default());
        let d = &r.deck;
        for (k, id) in [1, 2, 3, 10, 11, 20].into_iter().enumerate() {
            assert_eq!(d.grid_index(id), Some(k), "GRID {id}");
            assert_eq!(d.grids.items[k].id, id);
        }
        for id in [0, 4, 9, 12, 19, 21, u32::MAX] {
            assert_eq!(d.grid_index(id), None, "GRID {id}");
        }
    }
}
