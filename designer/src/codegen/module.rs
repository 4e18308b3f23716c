//! The controller file as one `pub mod <module> { … }` item (`order6`, or a
//! spec's `name`), for `include!`.
//!
//! `include!` cannot take a file that opens with inner attributes (`//!`
//! docs), so the file written for a build script wraps the certified items in
//! a module whose outer docs are the file's docs. The items are the same
//! syntax tree, re-printed by `prettyplease`; nothing else changes.

use super::template::TemplateError;

/// `code` (a whole `<module>.rs`) as the single item `pub mod name { … }`.
pub fn wrap(code: &str, name: &str) -> Result<String, TemplateError> {
    let parse = |e: syn::Error| TemplateError::Parse { name: "include!-module", message: e.to_string() };
    let file = syn::parse_file(code).map_err(parse)?;
    let attrs = file
        .attrs
        .into_iter()
        .map(|mut a| {
            a.style = syn::AttrStyle::Outer;
            a
        })
        .collect();
    let item = syn::ItemMod {
        attrs,
        vis: syn::parse_quote!(pub),
        unsafety: None,
        mod_token: Default::default(),
        ident: syn::parse_str::<syn::Ident>(name).map_err(|e| TemplateError::Parse {
            name: "include!-module",
            message: format!("`{name}` is not a module name: {e}"),
        })?,
        content: Some((Default::default(), file.items)),
        semi: None,
    };
    let wrapped = syn::File { shebang: None, attrs: vec![], items: vec![syn::Item::Mod(item)] };
    Ok(prettyplease::unparse(&wrapped))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inner_docs_become_the_module_docs() {
        let code = "//! About.\n/// One.\npub const ONE: u8 = 1;\n";
        let text = wrap(code, "order3").unwrap();
        assert!(!text.contains("//!"), "{text}");
        let file = syn::parse_file(&text).unwrap();
        assert!(file.attrs.is_empty());
        let [syn::Item::Mod(m)] = &file.items[..] else { panic!("one module: {text}") };
        assert_eq!(m.ident, "order3");
        assert_eq!(m.attrs.len(), 1);
        assert_eq!(m.content.as_ref().unwrap().1.len(), 1);
    }
}
