//! Errors of the built-up solver: each names the card and id it is about, and, once the
//! entry points have looked it up ([`FemError::located`]), the file and line of that card.

use thiserror::Error;

use crate::bdf::Deck;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum FemError {
    #[error("{}{card} {id}: {message}{}", at_prefix(.at), quoted(.quote))]
    Card {
        card: &'static str,
        id: u32,
        message: String,
        /// `file:line` of the card, when known.
        at: Option<String>,
        /// The card's first line as written.
        quote: Option<String>,
    },
    #[error("{0}")]
    Model(String),
}

fn at_prefix(at: &Option<String>) -> String {
    at.as_ref().map_or(String::new(), |a| format!("{a}: "))
}

fn quoted(q: &Option<String>) -> String {
    q.as_ref().map_or(String::new(), |q| format!("\n    | {q}"))
}

impl FemError {
    pub fn card(card: &'static str, id: u32, message: impl Into<String>) -> FemError {
        FemError::Card {
            card,
            id,
            message: message.into(),
            at: None,
            quote: None,
        }
    }

    /// The error with its card's file and line from `deck`, as the reader's diagnostics
    /// give them.
    pub fn located(self, deck: &Deck) -> FemError {
        match self {
            FemError::Card {
                card,
                id,
                message,
                at: None,
                ..
            } => {
                let loc = crate::bdf::xref::locate(deck, card, id);
                FemError::Card {
                    card,
                    id,
                    message,
                    at: loc.map(|l| deck.files.describe(l)),
                    quote: loc.and_then(|l| deck.files.quote(l)),
                }
            }
            other => other,
        }
    }
}
