//! An FMU packaged for another truck (`boomsim package`): its model description carries
//! that truck's start values and a guid of its own, and `resources/start-values.txt`
//! (`model_params::packaged`) gives the library the same values. This module decides, from
//! the instantiation token, which start values an instance begins with.

use crate::{description_of, Model};
use model_params::packaged;

/// The description and the start values an instantiation token (FMI 2.0's fmuGUID, FMI
/// 3.0's instantiationToken: the argument's name is `argument`) asks for: for the guid of one
/// of the binary's descriptions (the shipped one or another, [`crate::description_of`]),
/// that one's index and no values over its built-in ones; for another token, the index of
/// the description the resource folder's `start-values.txt` was packaged from (its `base`)
/// and that file's values, if the file belongs to that token. Anything else is refused with
/// a message naming the token and the file.
pub fn starts_for<M: Model>(
    argument: &str,
    token: Option<&str>,
    resource_location: Option<&str>,
) -> Result<(usize, Vec<(String, String)>), String> {
    let index_of = |guid: &str| {
        (0..)
            .map_while(description_of::<M>)
            .position(|d| d.guid == guid)
    };
    // the binary's guids: the shipped description's, then its others' (section counts)
    let own = match M::other_descriptions() {
        [] => M::GUID.to_string(),
        others => format!(
            "{} (or its other descriptions' {})",
            M::GUID,
            others.iter().map(|d| d.guid).collect::<Vec<_>>().join(", ")
        ),
    };
    let given = match token {
        Some(t) => match index_of(t) {
            Some(i) => return Ok((i, Vec::new())),
            None => t,
        },
        None => {
            return Err(format!(
                "{argument} NULL does not match this binary's {own}"
            ))
        }
    };
    let mismatch = |why: String| {
        format!(
            "{argument} \"{given}\" does not match this binary's {own} (modelDescription.xml and binary are from different builds) and {why}"
        )
    };
    let folder = resource_location
        .and_then(model_params::resources::file_uri_to_path)
        .ok_or_else(|| {
            mismatch("no resource folder was given to read packaged start values from".into())
        })?;
    // messages name the file in the resource folder, not its path: the same on every
    // platform
    let file = format!("resources/{}", packaged::FILE);
    let text = match std::fs::read_to_string(folder.join(packaged::FILE)) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(mismatch(format!(
                "the FMU has no {file} (a packaged FMU's start values)"
            )))
        }
        Err(e) => return Err(mismatch(format!("{file} cannot be read ({:?})", e.kind()))),
    };
    let starts = packaged::parse(&text).map_err(|e| format!("{file}: {e}"))?;
    if starts.guid != given {
        return Err(mismatch(format!("{file} belongs to {}", starts.guid)));
    }
    let index = index_of(&starts.base).ok_or_else(|| {
        mismatch(format!(
            "{file} was packaged from a description of another build ({})",
            starts.base
        ))
    })?;
    Ok((index, starts.values))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toy::Toy;

    #[test]
    fn the_built_in_guid_needs_no_file_and_another_needs_its_own() {
        assert_eq!(
            starts_for::<Toy>("fmuGUID", Some("{toy}"), None),
            Ok((0, vec![]))
        );
        let e = starts_for::<Toy>("instantiationToken", None, None).unwrap_err();
        assert_eq!(
            e,
            "instantiationToken NULL does not match this binary's {toy} (or its other descriptions' {toy-4})"
        );
        let e = starts_for::<Toy>("fmuGUID", Some("{truck}"), None).unwrap_err();
        assert!(e.contains("no resource folder"), "{e}");
        let dir = std::env::temp_dir().join(format!("packaged-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let uri = format!("file://{}", dir.display());
        let e = starts_for::<Toy>("fmuGUID", Some("{truck}"), Some(&uri)).unwrap_err();
        assert!(
            e.ends_with(
                "and the FMU has no resources/start-values.txt (a packaged FMU's start values)"
            ),
            "{e}"
        );
        std::fs::write(
            dir.join(packaged::FILE),
            "guid = {other}\nbase = {toy}\nm[2] = 5\n",
        )
        .unwrap();
        let e = starts_for::<Toy>("fmuGUID", Some("{truck}"), Some(&uri)).unwrap_err();
        assert!(e.ends_with("start-values.txt belongs to {other}"), "{e}");
        std::fs::write(
            dir.join(packaged::FILE),
            "guid = {truck}\nbase = {old}\nm[2] = 5\n",
        )
        .unwrap();
        let e = starts_for::<Toy>("fmuGUID", Some("{truck}"), Some(&uri)).unwrap_err();
        assert!(
            e.ends_with("was packaged from a description of another build ({old})"),
            "{e}"
        );
        std::fs::write(
            dir.join(packaged::FILE),
            "# x\nguid = {truck}\nbase = {toy}\nm[2] = 5\n",
        )
        .unwrap();
        assert_eq!(
            starts_for::<Toy>("fmuGUID", Some("{truck}"), Some(&uri)),
            Ok((0, vec![("m[2]".to_string(), "5".to_string())]))
        );
        assert_eq!(
            starts_for::<Toy>("fmuGUID", Some("{toy-4}"), None),
            Ok((1, vec![]))
        );
        std::fs::write(
            dir.join(packaged::FILE),
            "guid = {truck}\nbase = {toy-4}\nm[2] = 5\n",
        )
        .unwrap();
        assert_eq!(
            starts_for::<Toy>("fmuGUID", Some("{truck}"), Some(&uri)),
            Ok((1, vec![("m[2]".to_string(), "5".to_string())]))
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
