//! Reports for people and for scripts, written whole or not at all: the main job's files
//! ([`reduction`], [`validation`], [`run`], [`setup`]) from the typed results of
//! [`crate::job`], and the pieces they are made of (SVG plots, HTML, atomic writes, the
//! run's staged folder, the progress bar).

pub mod atomic;
pub mod folder;
pub mod html;
pub mod progress;
pub mod reduction;
pub mod run;
pub mod setup;
pub mod svg;
pub mod validation;
